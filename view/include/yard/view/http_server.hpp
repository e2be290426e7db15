#pragma once
/// A small HTTP/1.1 server (Boost.Beast) for yard-view: GET requests answered by a handler,
/// and server-sent-event streams fed by polling. It runs on the caller's thread in run(); its
/// handlers are called on that thread only. stop() may be called from any thread.

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

namespace yard::view {

/// The server cannot listen where it was asked to (a port in use, an address not here).
class ListenError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct HttpRequest {
  std::string path;                          ///< the target before '?', e.g. "/api/state"
  std::map<std::string, std::string> query;  ///< decoded parameters of the target
};

struct HttpResponse {
  unsigned status = 200;
  std::string content_type = "application/json";
  std::string body;
};

struct HttpRoutes {
  /// Answers a GET (or HEAD) of any path but the event stream's.
  std::function<HttpResponse(const HttpRequest&)> get;
  /// The event stream's path ("/api/events").
  std::string events_path;
  /// Polled every `poll` for each open stream: the next event's data when there is news since
  /// `cursor` (which it advances; 0 for a new stream), else nullopt.
  std::function<std::optional<std::string>(std::int64_t& cursor)> next_event;
  std::chrono::milliseconds poll{100};
};

class HttpServer {
 public:
  /// Binds `address`:`port` (port 0: one the system picks) and listens. Throws ListenError
  /// saying which address and why.
  HttpServer(const std::string& address, std::uint16_t port, HttpRoutes routes);
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  /// The port listened on.
  [[nodiscard]] std::uint16_t port() const { return port_; }
  /// Serves until stop().
  void run();
  /// Makes run() return soon; open connections are closed.
  void stop();
  /// Connections refused because this many were open already.
  static constexpr int kMaxConnections = 64;

 private:
  void accept();

  boost::asio::io_context io_;
  boost::asio::ip::tcp::acceptor acceptor_;
  HttpRoutes routes_;
  std::uint16_t port_ = 0;
  int open_ = 0;
};

}  // namespace yard::view
