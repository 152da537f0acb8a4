#include "ethoarena/console/http_server.hpp"

#include <fmt/format.h>

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/ssl.hpp>
#include <boost/asio/strand.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/ssl.hpp>
#include <boost/beast/websocket.hpp>
#include <boost/beast/websocket/ssl.hpp>
#include <deque>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>
#include <vector>

#include "ethoarena/common/error.hpp"
#include "ethoarena/console/flood_limit.hpp"

namespace ethoarena::console {
namespace {

namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
namespace net = boost::asio;
namespace ssl = net::ssl;
using tcp = net::ip::tcp;
using namespace std::chrono_literals;
using Message = std::shared_ptr<const std::string>;

/// The largest WebSocket message read at all (beyond it the connection closes); messages between
/// kMaxMessageBytes and this are read, dropped and counted.
constexpr std::size_t kMaxReadBytes = 64 * 1024;
constexpr std::uint32_t kMaxRequestBytes = 16 * 1024;

struct AtomicStats {
  std::atomic<std::uint64_t> clients{0}, connections{0}, unauthorized{0}, malformed{0}, unknown{0},
      bad_argument{0}, too_large{0}, flooded{0}, forbidden{0}, commands{0}, states_sent{0},
      states_replaced{0}, events_dropped{0};
};

/// What a WebSocket session offers the broadcaster (non-template face of WsSession<Stream>).
class Subscriber {
 public:
  virtual ~Subscriber() = default;
  virtual void deliver_state(const Message& m) = 0;
  virtual void deliver_frame(const Message& m) = 0;
  virtual void deliver_event(const Message& m) = 0;
};

/// Everything sessions share; lives longer than the io_context.
struct Shared {
  ServerOptions options;
  ConsoleBackend& backend;
  AtomicStats stats;
  std::uint64_t next_client = 1;                    // io thread only
  std::vector<std::weak_ptr<Subscriber>> sessions;  // io thread only

  template <class Fn>
  void for_each(Fn&& fn) {
    std::erase_if(sessions, [](const auto& w) { return w.expired(); });
    for (const auto& w : sessions) {
      if (auto s = w.lock()) fn(*s);
    }
  }
};

std::string remote_of(const tcp::socket& socket) {
  beast::error_code ec;
  const auto ep = socket.remote_endpoint(ec);
  if (ec) return "?";
  return fmt::format("{}:{}", ep.address().to_string(), ep.port());
}

template <class Stream>
tcp::socket& socket_of(Stream& s) {
  return beast::get_lowest_layer(s).socket();
}

// ---- WebSocket ------------------------------------------------------------------------------

template <class Stream>
class WsSession final : public Subscriber, public std::enable_shared_from_this<WsSession<Stream>> {
 public:
  WsSession(Stream&& stream, Shared& shared, ClientInfo info)
      : ws_(std::move(stream)),
        shared_(shared),
        info_(std::move(info)),
        flood_(shared.options.message_rate, shared.options.message_burst) {}

  ~WsSession() override {
    if (accepted_) {
      --shared_.stats.clients;
      shared_.backend.closed(info_);
    }
  }

  void run(http::request<http::string_body> req) {
    ws_.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
    ws_.read_message_max(kMaxReadBytes);
    ws_.async_accept(req,
                     beast::bind_front_handler(&WsSession::on_accept, this->shared_from_this()));
  }

  void deliver_state(const Message& m) override {
    if (state_) ++shared_.stats.states_replaced;
    state_ = m;
    write_next();
  }
  void deliver_frame(const Message& m) override {
    frame_ = m;
    write_next();
  }
  void deliver_event(const Message& m) override { enqueue(m); }

 private:
  void on_accept(beast::error_code ec) {
    if (ec) return;
    accepted_ = true;
    ++shared_.stats.clients;
    ++shared_.stats.connections;
    shared_.sessions.push_back(this->weak_from_this());
    enqueue(std::make_shared<const std::string>(shared_.backend.hello(info_)));
    do_read();
  }

  void do_read() {
    ws_.async_read(buffer_,
                   beast::bind_front_handler(&WsSession::on_read, this->shared_from_this()));
  }

  void on_read(beast::error_code ec, std::size_t /*bytes*/) {
    if (ec) {
      if (ec == websocket::error::message_too_big) ++shared_.stats.too_large;
      closed_ = true;
      return;
    }
    const std::string text = beast::buffers_to_string(buffer_.data());
    buffer_.consume(buffer_.size());
    handle(text, ws_.got_text());
    do_read();
  }

  void handle(const std::string& text, bool is_text) {
    if (!flood_.allow(FloodLimit::Clock::now())) {
      ++shared_.stats.flooded;
      if (++flood_dropped_ == 1)
        enqueue(std::make_shared<const std::string>(
            error_message("flood", "too many messages: dropped until the rate falls")));
      return;
    }
    flood_dropped_ = 0;
    if (!is_text) {
      ++shared_.stats.malformed;
      enqueue(std::make_shared<const std::string>(
          error_message("malformed", "binary messages are not accepted")));
      return;
    }
    const ParseResult parsed = parse_client_message(text);
    if (const auto* err = std::get_if<ProtocolError>(&parsed)) {
      switch (err->kind) {
        case ProtocolError::Kind::kTooLarge:
          ++shared_.stats.too_large;
          break;
        case ProtocolError::Kind::kMalformed:
          ++shared_.stats.malformed;
          break;
        case ProtocolError::Kind::kUnknownCommand:
          ++shared_.stats.unknown;
          break;
        case ProtocolError::Kind::kBadArgument:
          ++shared_.stats.bad_argument;
          break;
      }
      enqueue(
          std::make_shared<const std::string>(error_message(to_string(err->kind), err->message)));
      return;
    }
    const auto& command = std::get<ClientCommand>(parsed);
    if (needs_operator(command) && info_.identity.role != Role::kOperator) {
      ++shared_.stats.forbidden;
      enqueue(std::make_shared<const std::string>(error_message(
          "forbidden", fmt::format("{}: viewers cannot send commands", command_name(command)))));
      return;
    }
    ++shared_.stats.commands;
    enqueue(std::make_shared<const std::string>(shared_.backend.handle(info_, command)));
  }

  void enqueue(Message m) {
    if (queue_.size() >= shared_.options.queue_limit) {
      queue_.pop_front();
      ++shared_.stats.events_dropped;
    }
    queue_.push_back(std::move(m));
    write_next();
  }

  void write_next() {
    if (writing_ || closed_) return;
    Message next;
    bool text = true;
    if (!queue_.empty()) {
      next = std::move(queue_.front());
      queue_.pop_front();
    } else if (state_) {
      next = std::move(state_);
      state_.reset();
      ++shared_.stats.states_sent;
    } else if (frame_) {
      next = std::move(frame_);
      frame_.reset();
      text = false;
    } else {
      return;
    }
    writing_ = true;
    ws_.text(text);
    ws_.async_write(net::buffer(*next),
                    [self = this->shared_from_this(), next](beast::error_code ec, std::size_t) {
                      self->writing_ = false;
                      if (ec) {
                        self->closed_ = true;
                        return;
                      }
                      self->write_next();
                    });
  }

  websocket::stream<Stream> ws_;
  beast::flat_buffer buffer_;
  Shared& shared_;
  ClientInfo info_;
  FloodLimit flood_;
  std::uint64_t flood_dropped_ = 0;
  std::deque<Message> queue_;
  Message state_;
  Message frame_;
  bool writing_ = false;
  bool closed_ = false;
  bool accepted_ = false;
};

// ---- HTTP -----------------------------------------------------------------------------------

// An Origin header (sent by browsers) must name the host the request went to; other clients
// send none.
bool same_origin(std::string_view origin, std::string_view host) {
  if (origin.empty()) return true;
  const std::size_t scheme = origin.find("://");
  if (scheme == std::string_view::npos) return false;
  return origin.substr(scheme + 3) == host;
}

template <class Body>
void common_headers(http::response<Body>& res) {
  res.set(http::field::server, "ethoarena-console");
  res.set(http::field::cache_control, "no-store");
  res.set("X-Content-Type-Options", "nosniff");
  res.set("Content-Security-Policy",
          "default-src 'self'; img-src 'self' blob: data:; connect-src 'self' ws: wss:; "
          "style-src 'self'; script-src 'self'");
}

http::response<http::string_body> text_response(const http::request<http::string_body>& req,
                                                http::status status, std::string body,
                                                const std::string& type = "text/plain") {
  http::response<http::string_body> res{status, req.version()};
  common_headers(res);
  res.set(http::field::content_type, type);
  res.keep_alive(req.keep_alive());
  res.body() = std::move(body);
  res.prepare_payload();
  return res;
}

template <class Stream>
class HttpSession final : public std::enable_shared_from_this<HttpSession<Stream>> {
 public:
  HttpSession(Stream&& stream, Shared& shared) : stream_(std::move(stream)), shared_(shared) {
    remote_ = remote_of(socket_of(stream_));
  }

  void run() {
    if constexpr (std::is_same_v<Stream, beast::ssl_stream<beast::tcp_stream>>) {
      beast::get_lowest_layer(stream_).expires_after(10s);
      stream_.async_handshake(ssl::stream_base::server,
                              [self = this->shared_from_this()](beast::error_code ec) {
                                if (!ec) self->do_read();
                              });
    } else {
      do_read();
    }
  }

 private:
  void do_read() {
    parser_.emplace();
    parser_->header_limit(kMaxRequestBytes);
    parser_->body_limit(kMaxRequestBytes);
    beast::get_lowest_layer(stream_).expires_after(30s);
    http::async_read(stream_, buffer_, *parser_,
                     beast::bind_front_handler(&HttpSession::on_read, this->shared_from_this()));
  }

  void on_read(beast::error_code ec, std::size_t) {
    if (ec) {
      if (ec == http::error::end_of_stream) close();
      return;
    }
    http::request<http::string_body> req = parser_->release();
    const std::string target(req.target());
    const std::string token =
        request_token(target, req[http::field::authorization], req[http::field::cookie]);
    const auto identity = authorize(shared_.options.tokens, token);
    if (!identity) {
      ++shared_.stats.unauthorized;
      auto res = text_response(req, http::status::unauthorized,
                               "401 unauthorized: this console needs a token (?token=…)\n");
      res.set(http::field::www_authenticate, "Bearer realm=\"ethoarena-console\"");
      res.keep_alive(false);
      return send(std::move(res));
    }
    const std::string path(target_path(target));
    if (websocket::is_upgrade(req)) {
      if (path != "/ws") return send(text_response(req, http::status::not_found, "not found\n"));
      // Browsers let any site open a WebSocket anywhere: only the console's own page may.
      if (!same_origin(req[http::field::origin], req[http::field::host])) {
        ++shared_.stats.unauthorized;
        auto res = text_response(req, http::status::forbidden,
                                 "403 forbidden: a WebSocket from another site's page\n");
        res.keep_alive(false);
        return send(std::move(res));
      }
      if (shared_.stats.clients >= shared_.options.max_clients) {
        return send(text_response(req, http::status::service_unavailable, "too many clients\n"));
      }
      beast::get_lowest_layer(stream_).expires_never();
      ClientInfo info{shared_.next_client++, *identity, remote_};
      std::make_shared<WsSession<Stream>>(std::move(stream_), shared_, std::move(info))
          ->run(std::move(req));
      return;
    }
    if (req.method() != http::verb::get && req.method() != http::verb::head) {
      return send(text_response(req, http::status::method_not_allowed, "GET only\n"));
    }
    auto res = respond(req, path, *identity);
    // A token that came in the address becomes a cookie, so the page's own requests (modules,
    // style sheet) carry it too.
    if (shared_.options.tokens && !token.empty() && target.find("token=") != std::string::npos) {
      res.set(http::field::set_cookie,
              fmt::format("ethoarena_console={}; Path=/; HttpOnly; SameSite=Strict{}", token,
                          shared_.options.tls ? "; Secure" : ""));
    }
    if (req.method() == http::verb::head) res.body().clear();
    send(std::move(res));
  }

  http::response<http::string_body> respond(const http::request<http::string_body>& req,
                                            const std::string& path, const Identity& identity) {
    if (path.rfind("/api/", 0) == 0) {
      const ClientInfo info{0, identity, remote_};
      std::optional<HttpReply> reply;
      try {
        reply = shared_.backend.get(path.substr(5), info);
      } catch (const std::exception& e) {
        return text_response(req, http::status::internal_server_error, e.what());
      }
      if (!reply) return text_response(req, http::status::not_found, "no such API path\n");
      auto res = text_response(req, static_cast<http::status>(reply->status),
                               std::move(reply->body), reply->content_type);
      if (!reply->disposition.empty())
        res.set(http::field::content_disposition, reply->disposition);
      return res;
    }
    const auto file = static_file(shared_.options.web_root, path);
    if (!file) return text_response(req, http::status::not_found, "not found\n");
    std::ifstream in(*file, std::ios::binary);
    std::ostringstream body;
    body << in.rdbuf();
    return text_response(req, http::status::ok, body.str(), mime_type(*file));
  }

  void send(http::response<http::string_body>&& res) {
    auto sp = std::make_shared<http::response<http::string_body>>(std::move(res));
    http::async_write(stream_, *sp,
                      [self = this->shared_from_this(), sp](beast::error_code ec, std::size_t) {
                        if (ec) return;
                        if (sp->need_eof()) return self->close();
                        self->do_read();
                      });
  }

  void close() {
    beast::error_code ec;
    if constexpr (std::is_same_v<Stream, beast::ssl_stream<beast::tcp_stream>>) {
      beast::get_lowest_layer(stream_).expires_after(5s);
      stream_.async_shutdown([self = this->shared_from_this()](beast::error_code) {});
    } else {
      (void)socket_of(stream_).shutdown(tcp::socket::shutdown_send, ec);
    }
  }

  Stream stream_;
  Shared& shared_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
  std::string remote_;
};

}  // namespace

// ---- the server -----------------------------------------------------------------------------

struct HttpServer::Impl {
  Impl(ServerOptions options, ConsoleBackend& backend)
      : shared{std::move(options), backend}, acceptor(ioc) {}

  void accept() {
    acceptor.async_accept(net::make_strand(ioc), [this](beast::error_code ec, tcp::socket socket) {
      if (!ec) {
        if (ssl_ctx) {
          std::make_shared<HttpSession<beast::ssl_stream<beast::tcp_stream>>>(
              beast::ssl_stream<beast::tcp_stream>(beast::tcp_stream(std::move(socket)), *ssl_ctx),
              shared)
              ->run();
        } else {
          std::make_shared<HttpSession<beast::tcp_stream>>(beast::tcp_stream(std::move(socket)),
                                                           shared)
              ->run();
        }
      }
      if (acceptor.is_open()) accept();
    });
  }

  Shared shared;  // outlives the io_context (declared first, destroyed last)
  std::optional<ssl::context> ssl_ctx;
  net::io_context ioc{1};
  tcp::acceptor acceptor;
  std::uint16_t port = 0;
  std::thread thread;
};

HttpServer::HttpServer(ServerOptions options, ConsoleBackend& backend) {
  check_bind(options.listen.host, options.tokens.has_value());
  std::error_code fec;
  if (!std::filesystem::is_regular_file(options.web_root / "index.html", fec)) {
    throw Error(ErrorCategory::kIo,
                fmt::format("web root {}: no index.html there", options.web_root.string()));
  }
  impl_ = std::make_unique<Impl>(std::move(options), backend);
  auto& o = impl_->shared.options;
  if (o.tls) {
    impl_->ssl_ctx.emplace(ssl::context::tls_server);
    auto& ctx = *impl_->ssl_ctx;
    ctx.set_options(ssl::context::default_workarounds | ssl::context::no_sslv2 |
                    ssl::context::no_sslv3 | ssl::context::no_tlsv1 | ssl::context::no_tlsv1_1);
    beast::error_code ec;
    ctx.use_certificate_chain_file(o.tls->cert.string(), ec);
    if (ec) {
      throw Error(ErrorCategory::kIo,
                  fmt::format("--tls-cert {}: {}", o.tls->cert.string(), ec.message()));
    }
    ctx.use_private_key_file(o.tls->key.string(), ssl::context::pem, ec);
    if (ec) {
      throw Error(ErrorCategory::kIo,
                  fmt::format("--tls-key {}: {}", o.tls->key.string(), ec.message()));
    }
  }
  beast::error_code ec;
  const auto address =
      net::ip::make_address(o.listen.host == "localhost" ? "127.0.0.1" : o.listen.host, ec);
  if (ec) {
    throw Error(ErrorCategory::kUsage,
                fmt::format("listen address '{}': not an IP address", o.listen.host));
  }
  const tcp::endpoint endpoint{address, o.listen.port};
  auto& acc = impl_->acceptor;
  const auto fail = [&](const char* what) {
    return Error(ErrorCategory::kMiddleware, fmt::format("cannot {} {}:{}: {}", what, o.listen.host,
                                                         o.listen.port, ec.message()));
  };
  if (acc.open(endpoint.protocol(), ec)) throw fail("open a socket for");
  if (acc.set_option(net::socket_base::reuse_address(true), ec)) throw fail("set options on");
  if (acc.bind(endpoint, ec)) throw fail("listen on");
  if (acc.listen(net::socket_base::max_listen_connections, ec)) throw fail("listen on");
  impl_->port = acc.local_endpoint().port();
  impl_->accept();
  impl_->thread = std::thread([impl = impl_.get()] {
    for (;;) {
      try {
        impl->ioc.run();
        return;
      } catch (const std::exception&) {  // a handler threw (the backend): keep serving
      }
    }
  });
}

HttpServer::~HttpServer() {
  if (!impl_) return;
  impl_->ioc.stop();
  if (impl_->thread.joinable()) impl_->thread.join();
}

std::uint16_t HttpServer::port() const noexcept {
  return impl_->port;
}
bool HttpServer::tls() const noexcept {
  return impl_->ssl_ctx.has_value();
}

void HttpServer::publish_state(std::shared_ptr<const std::string> state) {
  net::post(impl_->ioc, [impl = impl_.get(), state = std::move(state)] {
    impl->shared.for_each([&](Subscriber& s) { s.deliver_state(state); });
  });
}

void HttpServer::publish_frame(std::shared_ptr<const std::string> frame) {
  net::post(impl_->ioc, [impl = impl_.get(), frame = std::move(frame)] {
    impl->shared.for_each([&](Subscriber& s) { s.deliver_frame(frame); });
  });
}

void HttpServer::publish_event(std::shared_ptr<const std::string> event) {
  net::post(impl_->ioc, [impl = impl_.get(), event = std::move(event)] {
    impl->shared.for_each([&](Subscriber& s) { s.deliver_event(event); });
  });
}

ServerStats HttpServer::stats() const {
  const auto& s = impl_->shared.stats;
  return {s.clients,      s.connections,     s.unauthorized,  s.malformed, s.unknown,
          s.bad_argument, s.too_large,       s.flooded,       s.forbidden, s.commands,
          s.states_sent,  s.states_replaced, s.events_dropped};
}

const char* mime_type(const std::filesystem::path& file) noexcept {
  const std::string ext = file.extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js" || ext == ".mjs") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".svg") return "image/svg+xml";
  if (ext == ".png") return "image/png";
  if (ext == ".json") return "application/json";
  return "application/octet-stream";
}

std::optional<std::filesystem::path> static_file(const std::filesystem::path& root,
                                                 std::string_view path) {
  if (path.empty() || path.front() != '/' || path.size() > 200) return std::nullopt;
  std::string_view rel = path.substr(1);
  if (rel.empty()) rel = "index.html";
  for (const char c : rel) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '.' || c == '_' || c == '-' || c == '/';
    if (!ok) return std::nullopt;
  }
  if (rel.find("..") != std::string_view::npos || rel.find("//") != std::string_view::npos ||
      rel.front() == '.')
    return std::nullopt;
  const std::filesystem::path file = root / std::filesystem::path(rel);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) return std::nullopt;
  return file;
}

}  // namespace ethoarena::console
