#include "ethoarena/console/access.hpp"

#include <fmt/format.h>

#include <charconv>
#include <fstream>
#include <sstream>
#include <vector>

#include "ethoarena/common/error.hpp"

namespace ethoarena::console {
namespace {

std::vector<std::string_view> fields(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t'))
      ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t')
      ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

bool printable_token(std::string_view t) {
  for (const char c : t) {
    if (c <= 0x20 || c >= 0x7f) return false;
  }
  return true;
}

// Constant-time equality of two strings of the same length.
bool same(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  unsigned char diff = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    diff |= static_cast<unsigned char>(a[i] ^ b[i]);
  return diff == 0;
}

std::string_view query_value(std::string_view query, std::string_view key) {
  while (!query.empty()) {
    const std::size_t amp = query.find('&');
    const std::string_view pair = query.substr(0, amp);
    const std::size_t eq = pair.find('=');
    if (eq != std::string_view::npos && pair.substr(0, eq) == key) return pair.substr(eq + 1);
    if (amp == std::string_view::npos) break;
    query.remove_prefix(amp + 1);
  }
  return {};
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && s.front() == ' ')
    s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ')
    s.remove_suffix(1);
  return s;
}

}  // namespace

const char* to_string(Role r) noexcept {
  return r == Role::kOperator ? "operator" : "viewer";
}

TokenTable TokenTable::parse(std::string_view text, const std::string& file) {
  TokenTable table;
  int line_no = 0;
  while (!text.empty()) {
    ++line_no;
    const std::size_t nl = text.find('\n');
    std::string_view line = text.substr(0, nl);
    text.remove_prefix(nl == std::string_view::npos ? text.size() : nl + 1);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos)
      line = line.substr(0, hash);
    const auto f = fields(line);
    if (f.empty()) continue;
    const SourceLocation where{file, line_no, 0};
    if (f.size() < 2 || f.size() > 3) {
      throw Error(ErrorCategory::kParse, where,
                  fmt::format("expected 'TOKEN ROLE [NAME]', got {} field(s)", f.size()));
    }
    const std::string_view token = f[0];
    if (token.size() < kMinTokenLength || token.size() > kMaxTokenLength ||
        !printable_token(token)) {
      throw Error(ErrorCategory::kParse, where,
                  fmt::format("a token must be {}..{} printable characters without spaces",
                              kMinTokenLength, kMaxTokenLength));
    }
    Identity id;
    if (f[1] == "operator") {
      id.role = Role::kOperator;
    } else if (f[1] == "viewer") {
      id.role = Role::kViewer;
    } else {
      throw Error(
          ErrorCategory::kParse, where,
          fmt::format("role '{}': expected viewer or operator", std::string(f[1].substr(0, 32))));
    }
    id.name = f.size() == 3 ? std::string(f[2].substr(0, 64))
                            : fmt::format("{}-{}", f[1], table.tokens_.size() + 1);
    if (!table.tokens_.emplace(std::string(token), std::move(id)).second) {
      throw Error(ErrorCategory::kParse, where, "this token is given twice");
    }
  }
  return table;
}

TokenTable TokenTable::load(const std::filesystem::path& file) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  if (ec) {
    throw Error(ErrorCategory::kIo,
                fmt::format("token file {}: cannot read it ({})", file.string(), ec.message()));
  }
  if (size > kMaxTokenFileBytes) {
    throw Error(ErrorCategory::kValidation, fmt::format("token file {}: {} bytes, at most {}",
                                                        file.string(), size, kMaxTokenFileBytes));
  }
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw Error(ErrorCategory::kIo, fmt::format("token file {}: cannot open it", file.string()));
  std::ostringstream text;
  text << in.rdbuf();
  return parse(text.str(), file.string());
}

std::optional<Identity> TokenTable::find(std::string_view token) const {
  std::optional<Identity> found;
  for (const auto& [t, id] : tokens_) {  // every entry compared: no early exit on a match
    if (same(t, token)) found = id;
  }
  return found;
}

std::string_view target_path(std::string_view target) noexcept {
  return target.substr(0, target.find('?'));
}

std::string request_token(std::string_view target, std::string_view authorization,
                          std::string_view cookie) {
  if (const std::size_t q = target.find('?'); q != std::string_view::npos) {
    const std::string_view v = query_value(target.substr(q + 1), "token");
    if (!v.empty()) return std::string(v);
  }
  authorization = trim(authorization);
  if (authorization.size() > 7 && authorization.substr(0, 7) == "Bearer ")
    return std::string(trim(authorization.substr(7)));
  while (!cookie.empty()) {
    const std::size_t semi = cookie.find(';');
    const std::string_view pair = trim(cookie.substr(0, semi));
    if (pair.size() > 18 && pair.substr(0, 18) == "ethoarena_console=")
      return std::string(pair.substr(18));
    if (semi == std::string_view::npos) break;
    cookie.remove_prefix(semi + 1);
  }
  return {};
}

std::optional<Identity> authorize(const std::optional<TokenTable>& tokens, std::string_view token) {
  if (!tokens) return Identity{Role::kOperator, "local"};
  return tokens->find(token);
}

void check_bind(std::string_view address, bool have_tokens) {
  const bool loopback =
      address == "localhost" || address == "::1" || address.substr(0, 4) == "127.";
  if (!loopback && !have_tokens) {
    throw Error(ErrorCategory::kUsage,
                fmt::format("listening on {} (not a loopback address) needs --tokens FILE: anyone "
                            "who reaches the port could otherwise control the run",
                            address));
  }
}

ListenAddress parse_listen_address(std::string_view text) {
  const auto fail = [&] {
    return Error(ErrorCategory::kUsage,
                 fmt::format("listen address '{}': expected HOST:PORT, e.g. 127.0.0.1:8080 or "
                             "[::1]:8080 (port 0: any free port)",
                             std::string(text.substr(0, 80))));
  };
  const std::size_t colon = text.rfind(':');
  if (colon == std::string_view::npos || colon == 0) throw fail();
  std::string_view host = text.substr(0, colon);
  const std::string_view port_text = text.substr(colon + 1);
  if (host.front() == '[') {
    if (host.size() < 3 || host.back() != ']') throw fail();
    host = host.substr(1, host.size() - 2);
  }
  unsigned port = 0;
  const auto [end, ec] =
      std::from_chars(port_text.data(), port_text.data() + port_text.size(), port);
  if (ec != std::errc() || end != port_text.data() + port_text.size() || port > 65535 ||
      port_text.empty()) {
    throw fail();
  }
  return {std::string(host), static_cast<std::uint16_t>(port)};
}

}  // namespace ethoarena::console
