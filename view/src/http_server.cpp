#include "yard/view/http_server.hpp"

#include <boost/asio/steady_timer.hpp>
#include <boost/asio/write.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <memory>

namespace yard::view {
namespace {

namespace beast = boost::beast;
namespace http = beast::http;
namespace asio = boost::asio;
using tcp = asio::ip::tcp;

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::string percent_decoded(std::string_view text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '+') {
      out += ' ';
    } else if (text[i] == '%' && i + 2 < text.size() && hex_value(text[i + 1]) >= 0 && hex_value(text[i + 2]) >= 0) {
      out += static_cast<char>(hex_value(text[i + 1]) * 16 + hex_value(text[i + 2]));
      i += 2;
    } else {
      out += text[i];
    }
  }
  return out;
}

HttpRequest parse_target(std::string_view target) {
  HttpRequest request;
  const auto question = target.find('?');
  request.path = percent_decoded(target.substr(0, question));
  if (question == std::string_view::npos) return request;
  std::string_view query = target.substr(question + 1);
  while (!query.empty()) {
    const auto amp = query.find('&');
    const auto pair = query.substr(0, amp);
    const auto eq = pair.find('=');
    if (!pair.empty()) {
      request.query[percent_decoded(pair.substr(0, eq))] =
          eq == std::string_view::npos ? std::string() : percent_decoded(pair.substr(eq + 1));
    }
    if (amp == std::string_view::npos) break;
    query.remove_prefix(amp + 1);
  }
  return request;
}

/// One connection: requests answered in turn (keep-alive), or, once it asks for the event
/// stream, an endless response of server-sent events until either side closes.
class Session : public std::enable_shared_from_this<Session> {
 public:
  Session(tcp::socket socket, const HttpRoutes& routes, int& open)
      : socket_(std::move(socket)), timer_(socket_.get_executor()), routes_(routes), open_(open) {
    ++open_;
  }
  ~Session() { --open_; }
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  void read() {
    parser_.emplace();
    parser_->body_limit(16 * 1024);
    http::async_read(socket_, buffer_, *parser_, [self = shared_from_this()](beast::error_code ec, std::size_t) {
      if (!ec) self->answer();
    });
  }

 private:
  void answer() {
    const auto& request = parser_->get();
    const HttpRequest parsed = parse_target(std::string_view(request.target().data(), request.target().size()));
    if ((request.method() == http::verb::get) && parsed.path == routes_.events_path) return start_events();
    HttpResponse reply;
    if (request.method() != http::verb::get && request.method() != http::verb::head) {
      reply = {405, "application/json", R"({"error":"only GET and HEAD"})"};
    } else {
      reply = routes_.get(parsed);
    }
    auto response =
        std::make_shared<http::response<http::string_body>>(static_cast<http::status>(reply.status), request.version());
    response->set(http::field::server, "yard-view");
    response->set(http::field::content_type, reply.content_type);
    response->set(http::field::cache_control, "no-store");
    response->keep_alive(request.keep_alive());
    if (request.method() == http::verb::head) {
      response->content_length(reply.body.size());
    } else {
      response->body() = std::move(reply.body);
      response->prepare_payload();
    }
    http::async_write(socket_, *response, [self = shared_from_this(), response](beast::error_code ec, std::size_t) {
      if (ec) return;
      if (!response->keep_alive()) {
        beast::error_code ignored;
        self->socket_.shutdown(tcp::socket::shutdown_send, ignored);
        return;
      }
      self->read();
    });
  }

  void start_events() {
    auto head = std::make_shared<std::string>(
        "HTTP/1.1 200 OK\r\nServer: yard-view\r\nContent-Type: text/event-stream\r\n"
        "Cache-Control: no-store\r\nConnection: close\r\n\r\n");
    asio::async_write(socket_, asio::buffer(*head),
                      [self = shared_from_this(), head](beast::error_code ec, std::size_t) {
                        if (!ec) self->send_event();
                      });
  }

  void send_event() {
    if (auto data = routes_.next_event(cursor_)) {
      auto event = std::make_shared<std::string>("data: " + *data + "\n\n");
      asio::async_write(socket_, asio::buffer(*event),
                        [self = shared_from_this(), event](beast::error_code ec, std::size_t) {
                          if (!ec) self->wait_for_news();
                        });
      return;
    }
    wait_for_news();
  }

  void wait_for_news() {
    timer_.expires_after(routes_.poll);
    timer_.async_wait([self = shared_from_this()](beast::error_code ec) {
      if (!ec && self->socket_.is_open()) self->send_event();
    });
  }

  tcp::socket socket_;
  asio::steady_timer timer_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
  const HttpRoutes& routes_;
  int& open_;
  std::int64_t cursor_ = 0;
};

}  // namespace

HttpServer::HttpServer(const std::string& address, std::uint16_t port, HttpRoutes routes)
    : acceptor_(io_), routes_(std::move(routes)) {
  beast::error_code ec;
  const auto ip = asio::ip::make_address(address, ec);
  if (ec) throw ListenError("cannot listen on " + address + ": not an IP address");
  const tcp::endpoint endpoint(ip, port);
  const std::string where = address + ":" + std::to_string(port);
  if (acceptor_.open(endpoint.protocol(), ec); ec) throw ListenError("cannot listen on " + where + ": " + ec.message());
  // A port left in TIME_WAIT by an earlier view can be bound again; one in use cannot.
  acceptor_.set_option(asio::socket_base::reuse_address(true), ec);
  if (acceptor_.bind(endpoint, ec); ec) {
    throw ListenError(
        "cannot listen on " + where + ": " + ec.message() +
        (ec == asio::error::address_in_use ? " (another program serves there: pick another --port)" : ""));
  }
  if (acceptor_.listen(asio::socket_base::max_listen_connections, ec); ec) {
    throw ListenError("cannot listen on " + where + ": " + ec.message());
  }
  port_ = acceptor_.local_endpoint().port();
}

HttpServer::~HttpServer() = default;

void HttpServer::accept() {
  acceptor_.async_accept([this](beast::error_code ec, tcp::socket socket) {
    if (ec) {
      if (acceptor_.is_open()) accept();
      return;
    }
    if (open_ < kMaxConnections) std::make_shared<Session>(std::move(socket), routes_, open_)->read();
    accept();
  });
}

void HttpServer::run() {
  accept();
  io_.run();
}

void HttpServer::stop() {
  asio::post(io_, [this] {
    beast::error_code ignored;
    acceptor_.close(ignored);
    io_.stop();
  });
}

}  // namespace yard::view
