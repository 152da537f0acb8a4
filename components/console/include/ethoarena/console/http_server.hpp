#pragma once
/// @file
/// The console's HTTP + WebSocket server (Boost.Beast on one Asio thread; TLS with OpenSSL when a
/// certificate is given). It serves the static page from a web root, the JSON API of a
/// ConsoleBackend, and one WebSocket (/ws) per browser. Every request is authorised first
/// (access.hpp: 401 without a valid token when tokens are configured, also for the WebSocket
/// upgrade). Towards each browser the newest state and the newest frame replace older ones that
/// were not sent yet (a slow browser gets fewer updates, never a growing queue, and never slows
/// the others); events and replies go through a bounded queue per client (oldest dropped, counted).
/// From each browser: at most kMaxMessageBytes per message and a flood limit; malformed, unknown,
/// forbidden (viewer) and flooding messages are dropped and counted (stats()).

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "ethoarena/console/access.hpp"
#include "ethoarena/console/protocol.hpp"

namespace ethoarena::console {

/// One connected browser.
struct ClientInfo {
  std::uint64_t id = 0;  ///< 1, 2, … in connection order
  Identity identity;
  std::string remote;  ///< "address:port"
};

/// An HTTP response of the backend.
struct HttpReply {
  int status = 200;
  std::string content_type = "application/json";
  std::string body;
  std::string disposition;  ///< Content-Disposition when not empty (downloads)
};

/// What the server asks of the console. Called on the server's thread.
class ConsoleBackend {
 public:
  virtual ~ConsoleBackend() = default;
  /// GET /api/<path> (path without "/api/"); nullopt: 404.
  virtual std::optional<HttpReply> get(const std::string& path, const ClientInfo& client) = 0;
  /// The first message a new WebSocket client gets (who it is, the current state, recent events).
  virtual std::string hello(const ClientInfo& client) = 0;
  /// A valid command of a client allowed to send it; returns the reply message.
  virtual std::string handle(const ClientInfo& client, const ClientCommand& command) = 0;
  /// The client's WebSocket closed.
  virtual void closed(const ClientInfo& client) = 0;
};

struct TlsFiles {
  std::filesystem::path cert;  ///< PEM certificate chain
  std::filesystem::path key;   ///< PEM private key
};

struct ServerOptions {
  ListenAddress listen{"127.0.0.1", 8080};
  std::optional<TokenTable> tokens;  ///< required for a non-loopback address (check_bind)
  std::filesystem::path web_root;    ///< the static page (index.html, *.js, *.css)
  std::optional<TlsFiles> tls;
  std::size_t queue_limit = 64;  ///< events/replies waiting per client
  double message_rate = 40;      ///< messages per second per client (flood limit) …
  double message_burst = 80;     ///< … and burst
  std::size_t max_clients = 64;  ///< WebSocket clients at once (more: 503)
};

/// Counters of what the server refused or dropped (all since start).
struct ServerStats {
  std::uint64_t clients = 0;          ///< WebSocket clients now
  std::uint64_t connections = 0;      ///< WebSocket clients ever
  std::uint64_t unauthorized = 0;     ///< refused: 401 (token), 403 (foreign origin)
  std::uint64_t malformed = 0;        ///< not JSON, not an object, no cmd, binary frames
  std::uint64_t unknown = 0;          ///< unknown commands
  std::uint64_t bad_argument = 0;     ///< known commands with bad arguments
  std::uint64_t too_large = 0;        ///< messages over kMaxMessageBytes
  std::uint64_t flooded = 0;          ///< messages over the flood limit
  std::uint64_t forbidden = 0;        ///< commands from viewers
  std::uint64_t commands = 0;         ///< commands handled
  std::uint64_t states_sent = 0;      ///< state messages written to clients
  std::uint64_t states_replaced = 0;  ///< states replaced before they were sent (slow clients)
  std::uint64_t events_dropped = 0;   ///< events/replies dropped from full queues
};

class HttpServer {
 public:
  /// Binds and starts serving on its own thread. Throws ethoarena::Error: usage (non-loopback
  /// without tokens), io (TLS files unreadable, web root missing), middleware (cannot bind).
  HttpServer(ServerOptions options, ConsoleBackend& backend);
  ~HttpServer();
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  /// The bound port (the one chosen when the address said port 0).
  [[nodiscard]] std::uint16_t port() const noexcept;
  [[nodiscard]] bool tls() const noexcept;
  /// Sends `state` to every client; one not sent yet is replaced (thread-safe).
  void publish_state(std::shared_ptr<const std::string> state);
  /// Sends a binary message (a JPEG frame with its header) to every client, latest wins.
  void publish_frame(std::shared_ptr<const std::string> frame);
  /// Queues an event message for every client (bounded; thread-safe).
  void publish_event(std::shared_ptr<const std::string> event);
  [[nodiscard]] ServerStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The content type of a static file by its extension.
[[nodiscard]] const char* mime_type(const std::filesystem::path& file) noexcept;
/// The file under `root` a request path names ("/" → index.html), or nullopt for anything that is
/// not a plain relative path of [A-Za-z0-9._-/] without "..", or is no regular file.
[[nodiscard]] std::optional<std::filesystem::path> static_file(const std::filesystem::path& root,
                                                               std::string_view path);

}  // namespace ethoarena::console
