#pragma once
/// @file
/// ReplayServer: a tiny HTTP/1.0-style server for `fs_view serve`, bound to the loopback interface only
/// (Boost.Asio, header-only, single thread). GET / (or /index.html) serves the viewer page, GET /data.json the
/// game; anything else is 404, other methods 405, malformed or oversized requests 400. Each response closes the
/// connection. Meant for large logs, whose JSON is then not embedded in the page.

#include <memory>
#include <string>

#include "fs/common/result.h"

namespace fs::viz {

struct ReplayServerOptions {
  std::string host = "127.0.0.1";       ///< bind address; must be a loopback address (127.0.0.0/8 or ::1)
  unsigned short port = 8080;           ///< TCP port; 0 = any free port (see ReplayServer::port())
  std::size_t max_request_bytes = 8192; ///< larger request heads are answered with 400
  /// Error naming the field, value and rule.
  Status validate() const;
};

class ReplayServer {
 public:
  /// Binds and listens; throws std::runtime_error when the options are invalid or the port is taken.
  ReplayServer(std::string page_html, std::string data_json, ReplayServerOptions options = {});
  ~ReplayServer();
  ReplayServer(const ReplayServer&) = delete;
  ReplayServer& operator=(const ReplayServer&) = delete;

  /// The bound port (the chosen one when options.port was 0).
  unsigned short port() const;
  /// "http://127.0.0.1:PORT/".
  std::string url() const;
  /// Serves until stop() is called or, with `stop_on_signals`, SIGINT or SIGTERM arrives.
  void run(bool stop_on_signals);
  /// Makes run() return soon; safe from any thread.
  void stop();
  /// Number of requests answered so far.
  long requests_served() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fs::viz
