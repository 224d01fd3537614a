#include "fs/viz/replay_server.h"

#include <atomic>
#include <optional>
#include <boost/asio.hpp>
#include <stdexcept>

namespace fs::viz {
namespace asio = boost::asio;
using asio::ip::tcp;

Status ReplayServerOptions::validate() const {
  boost::system::error_code ec;
  const auto addr = asio::ip::make_address(host, ec);
  if (ec) return Error{"ReplayServerOptions.host = '" + host + "': not an IP address"};
  if (!addr.is_loopback())
    return Error{"ReplayServerOptions.host = '" + host + "': must be a loopback address (the viewer is local only)"};
  if (max_request_bytes < 256)
    return Error{"ReplayServerOptions.max_request_bytes = " + std::to_string(max_request_bytes) + ": must be >= 256"};
  return ok_status();
}

struct ReplayServer::Impl {
  Impl(std::string page, std::string data, ReplayServerOptions opt)
      : page_(std::move(page)), data_(std::move(data)), options_(std::move(opt)), acceptor_(io_) {}

  void listen() {
    const tcp::endpoint ep(asio::ip::make_address(options_.host), options_.port);
    acceptor_.open(ep.protocol());
    acceptor_.set_option(tcp::acceptor::reuse_address(true));
    acceptor_.bind(ep);
    acceptor_.listen();
  }

  struct Session : std::enable_shared_from_this<Session> {
    Session(Impl& server, tcp::socket socket)
        : server_(server), socket_(std::move(socket)), buffer_(server.options_.max_request_bytes) {}

    void start() {
      auto self = shared_from_this();
      asio::async_read_until(socket_, buffer_, "\r\n\r\n",
                             [self](boost::system::error_code ec, std::size_t) { self->on_request(ec); });
    }

    void on_request(boost::system::error_code ec) {
      if (ec && ec != asio::error::not_found) return;  // client went away
      if (ec == asio::error::not_found) return respond(400, "text/plain", "request head too large\n");
      std::istream in(&buffer_);
      std::string method, target, version;
      in >> method >> target >> version;
      if (method.empty() || target.empty() || version.rfind("HTTP/", 0) != 0)
        return respond(400, "text/plain", "malformed request line\n");
      if (method != "GET" && method != "HEAD") return respond(405, "text/plain", "only GET is supported\n");
      head_only_ = method == "HEAD";
      const std::string path = target.substr(0, target.find('?'));
      if (path == "/" || path == "/index.html") return respond(200, "text/html; charset=utf-8", server_.page_);
      if (path == "/data.json") return respond(200, "application/json", server_.data_);
      return respond(404, "text/plain", "not found: " + path + "\n");
    }

    void respond(int status, const std::string& type, const std::string& body) {
      const char* reason = status == 200 ? "OK" : status == 400 ? "Bad Request" : status == 404 ? "Not Found"
                                                                                  : "Method Not Allowed";
      head_ = "HTTP/1.1 " + std::to_string(status) + " " + reason + "\r\nContent-Type: " + type +
              "\r\nContent-Length: " + std::to_string(body.size()) +
              "\r\nCache-Control: no-store\r\nConnection: close\r\n\r\n";
      body_ = &body;
      if (status != 200) {
        owned_body_ = body;
        body_ = &owned_body_;
      }
      std::vector<asio::const_buffer> bufs{asio::buffer(head_)};
      if (!head_only_) bufs.push_back(asio::buffer(*body_));
      auto self = shared_from_this();
      ++server_.served_;
      asio::async_write(socket_, bufs, [self](boost::system::error_code, std::size_t) {
        boost::system::error_code ignored;
        self->socket_.shutdown(tcp::socket::shutdown_both, ignored);
        self->socket_.close(ignored);
      });
    }

    Impl& server_;
    tcp::socket socket_;
    asio::streambuf buffer_;
    std::string head_, owned_body_;
    const std::string* body_ = nullptr;
    bool head_only_ = false;
  };

  void accept() {
    acceptor_.async_accept([this](boost::system::error_code ec, tcp::socket socket) {
      if (!acceptor_.is_open()) return;
      if (!ec) std::make_shared<Session>(*this, std::move(socket))->start();
      accept();
    });
  }

  std::string page_, data_;
  ReplayServerOptions options_;
  asio::io_context io_;
  tcp::acceptor acceptor_;
  std::atomic<long> served_{0};
};

ReplayServer::ReplayServer(std::string page_html, std::string data_json, ReplayServerOptions options) {
  if (auto st = options.validate(); !st) throw std::runtime_error(st.error().message);
  impl_ = std::make_unique<Impl>(std::move(page_html), std::move(data_json), std::move(options));
  try {
    impl_->listen();
  } catch (const boost::system::system_error& e) {
    throw std::runtime_error("cannot listen on " + impl_->options_.host + ":" +
                             std::to_string(impl_->options_.port) + ": " + e.code().message());
  }
}

ReplayServer::~ReplayServer() = default;

unsigned short ReplayServer::port() const { return impl_->acceptor_.local_endpoint().port(); }

std::string ReplayServer::url() const {
  const auto addr = impl_->acceptor_.local_endpoint().address();
  const std::string host = addr.is_v6() ? "[" + addr.to_string() + "]" : addr.to_string();
  return "http://" + host + ":" + std::to_string(port()) + "/";
}

void ReplayServer::run(bool stop_on_signals) {
  std::optional<asio::signal_set> signals;
  if (stop_on_signals) {
    signals.emplace(impl_->io_, SIGINT, SIGTERM);
    signals->async_wait([this](boost::system::error_code ec, int) {
      if (!ec) stop();
    });
  }
  impl_->accept();
  impl_->io_.run();
}

void ReplayServer::stop() {
  asio::post(impl_->io_, [this] {
    boost::system::error_code ignored;
    impl_->acceptor_.close(ignored);
    impl_->io_.stop();
  });
}

long ReplayServer::requests_served() const { return impl_->served_.load(); }

}  // namespace fs::viz
