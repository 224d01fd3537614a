#include "fs/viz/replay_server.h"

#include <gtest/gtest.h>

#include <boost/asio.hpp>
#include <thread>

namespace fs::viz {
namespace {
namespace asio = boost::asio;
using asio::ip::tcp;

// Sends `request` raw and returns the whole response.
std::string exchange(unsigned short port, const std::string& request) {
  asio::io_context io;
  tcp::socket s(io);
  s.connect({asio::ip::make_address("127.0.0.1"), port});
  asio::write(s, asio::buffer(request));
  std::string out;
  boost::system::error_code ec;
  char buf[4096];
  for (;;) {
    const std::size_t n = s.read_some(asio::buffer(buf), ec);
    out.append(buf, n);
    if (ec) break;
  }
  return out;
}

TEST(ReplayServer, ServesPageAndDataOnLoopbackAndStops) {
  ReplayServerOptions opt;
  opt.port = 0;
  ReplayServer server("<html>page</html>", "{\"frames\":[]}", opt);
  EXPECT_NE(server.port(), 0);
  EXPECT_EQ(server.url(), "http://127.0.0.1:" + std::to_string(server.port()) + "/");
  std::thread t([&] { server.run(false); });
  const std::string page = exchange(server.port(), "GET / HTTP/1.1\r\nHost: x\r\n\r\n");
  EXPECT_EQ(page.rfind("HTTP/1.1 200 OK\r\n", 0), 0u) << page;
  EXPECT_NE(page.find("Content-Type: text/html"), std::string::npos);
  EXPECT_NE(page.find("\r\n\r\n<html>page</html>"), std::string::npos);
  const std::string data = exchange(server.port(), "GET /data.json?x=1 HTTP/1.1\r\n\r\n");
  EXPECT_NE(data.find("application/json"), std::string::npos);
  EXPECT_NE(data.find("Content-Length: 13\r\n"), std::string::npos);
  EXPECT_NE(data.find("{\"frames\":[]}"), std::string::npos);
  EXPECT_EQ(exchange(server.port(), "GET /etc/passwd HTTP/1.1\r\n\r\n").rfind("HTTP/1.1 404", 0), 0u);
  EXPECT_EQ(exchange(server.port(), "POST / HTTP/1.1\r\n\r\n").rfind("HTTP/1.1 405", 0), 0u);
  EXPECT_EQ(exchange(server.port(), "garbage\r\n\r\n").rfind("HTTP/1.1 400", 0), 0u);
  EXPECT_EQ(exchange(server.port(), "GET / HTTP/1.1\r\nX: " + std::string(20000, 'a') + "\r\n\r\n")
                .rfind("HTTP/1.1 400", 0),
            0u);
  const std::string head = exchange(server.port(), "HEAD / HTTP/1.1\r\n\r\n");
  EXPECT_EQ(head.find("<html>"), std::string::npos);
  EXPECT_EQ(server.requests_served(), 7);
  server.stop();
  t.join();
}

TEST(ReplayServer, RefusesNonLoopbackHosts) {
  ReplayServerOptions opt;
  opt.host = "0.0.0.0";
  EXPECT_NE(opt.validate().error().message.find("loopback"), std::string::npos);
  EXPECT_THROW(ReplayServer("", "", opt), std::runtime_error);
  opt.host = "not-an-ip";
  EXPECT_FALSE(opt.validate().ok());
}

TEST(ReplayServer, TakenPortIsAClearError) {
  ReplayServerOptions opt;
  opt.port = 0;
  ReplayServer first("", "", opt);
  opt.port = first.port();
  try {
    ReplayServer second("", "", opt);
    // reuse_address may allow a second bind on some kernels only when nothing listens; here one does.
    FAIL() << "second server bound to a taken port";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot listen"), std::string::npos);
  }
}

}  // namespace
}  // namespace fs::viz
