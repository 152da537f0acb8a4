#pragma once
/// @file
/// Who may use the console: the token file (`--tokens FILE`: one `TOKEN ROLE [NAME]` per line, role
/// viewer or operator) and the decision for one request. Without a token file only a loopback
/// listener is allowed and every local client is an operator named "local"; with one, every
/// request must present a known token (the `token` query parameter, an `Authorization: Bearer`
/// header or the console's cookie) or is refused (HTTP 401, no WebSocket). Pure C++.

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace ethoarena::console {

enum class Role : std::uint8_t { kViewer, kOperator };
[[nodiscard]] const char* to_string(Role r) noexcept;

/// Who a connection is: its role and the name commands are logged with.
struct Identity {
  Role role = Role::kViewer;
  std::string name;
};

/// The largest token file read (a real one is a few lines).
inline constexpr std::size_t kMaxTokenFileBytes = 64 * 1024;
/// Tokens are 16..128 printable ASCII characters without spaces.
inline constexpr std::size_t kMinTokenLength = 16;
inline constexpr std::size_t kMaxTokenLength = 128;

class TokenTable {
 public:
  /// Parses the text of a token file (`#` comments, blank lines). Throws ethoarena::Error (parse)
  /// "FILE:LINE: …" naming what was expected: a role other than viewer/operator, a token that is
  /// too short, too long or not printable, a token given twice, more than 3 fields.
  [[nodiscard]] static TokenTable parse(std::string_view text, const std::string& file);
  /// Reads and parses a file (Error io when unreadable, validation when over kMaxTokenFileBytes).
  [[nodiscard]] static TokenTable load(const std::filesystem::path& file);

  /// The identity of a token, or nullopt. Compares in time independent of where tokens differ.
  [[nodiscard]] std::optional<Identity> find(std::string_view token) const;
  [[nodiscard]] std::size_t size() const noexcept { return tokens_.size(); }

 private:
  std::map<std::string, Identity, std::less<>> tokens_;
};

/// The token a request carries: the `token` query parameter of `target`, else the Bearer token of
/// `authorization`, else the `ethoarena_console` cookie of `cookie`. Empty when there is none.
[[nodiscard]] std::string request_token(std::string_view target, std::string_view authorization,
                                        std::string_view cookie);

/// The path of a request target without its query ("/api/state?token=x" → "/api/state").
[[nodiscard]] std::string_view target_path(std::string_view target) noexcept;

/// The access rule: with tokens, the token's identity or nullopt (refuse); without, every client is
/// the local operator (the listener is loopback-only, checked at start by check_bind()).
[[nodiscard]] std::optional<Identity> authorize(const std::optional<TokenTable>& tokens,
                                                std::string_view token);

/// Throws Error (usage) when `address` is not a loopback address and there are no tokens.
void check_bind(std::string_view address, bool have_tokens);

/// Parses "HOST:PORT" (IPv4 dotted quad or [IPv6]); Error (usage) naming what was expected.
struct ListenAddress {
  std::string host;
  std::uint16_t port = 0;
};
[[nodiscard]] ListenAddress parse_listen_address(std::string_view text);

}  // namespace ethoarena::console
