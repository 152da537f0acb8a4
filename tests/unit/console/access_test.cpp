// Who may use the console: the token file's format (errors name file:line and what was expected),
// where a request's token is found, and the bind rule (no tokens: loopback only).
#include "ethoarena/console/access.hpp"

#include <gtest/gtest.h>

#include "ethoarena/common/error.hpp"

namespace ethoarena::console {
namespace {

const std::string kOp = "op-token-0123456789";
const std::string kView = "viewer-token-abcdefgh";

TEST(ConsoleTokens, ParsesRolesNamesAndComments) {
  const auto t = TokenTable::parse(
      "# lab tokens\n" + kOp + " operator alice\n\n" + kView + "\tviewer   # the projector\n",
      "lab.tokens");
  EXPECT_EQ(t.size(), 2u);
  const auto op = t.find(kOp);
  ASSERT_TRUE(op);
  EXPECT_EQ(op->role, Role::kOperator);
  EXPECT_EQ(op->name, "alice");
  const auto view = t.find(kView);
  ASSERT_TRUE(view);
  EXPECT_EQ(view->role, Role::kViewer);
  EXPECT_EQ(view->name, "viewer-2");
  EXPECT_FALSE(t.find("op-token-012345678"));  // a prefix is no token
  EXPECT_FALSE(t.find(""));
}

TEST(ConsoleTokens, ErrorsNameFileLineAndWhatWasExpected) {
  struct Case {
    std::string text;
    std::string expected;
  };
  for (const auto& c : std::vector<Case>{
           {"\n" + kOp + " admin\n",
            "lab.tokens:2: parse error: role 'admin': expected viewer or operator"},
           {"short operator\n", "lab.tokens:1: parse error: a token must be 16..128 printable"},
           {kOp + "\n", "lab.tokens:1: parse error: expected 'TOKEN ROLE [NAME]', got 1 field(s)"},
           {kOp + " operator a b\n", "got 4 field(s)"},
           {kOp + " operator\n" + kOp + " viewer\n",
            "lab.tokens:2: parse error: this token is given twice"},
           {std::string(200, 'x') + " viewer\n", "16..128"},
       }) {
    try {
      (void)TokenTable::parse(c.text, "lab.tokens");
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos) << e.what();
    }
  }
}

TEST(ConsoleTokens, UnreadableFileIsAnIoError) {
  try {
    (void)TokenTable::load("/nonexistent/dir/tokens");
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kIo);
  }
}

TEST(ConsoleAccess, TokenComesFromQueryBearerOrCookie) {
  EXPECT_EQ(request_token("/api/state?x=1&token=abc", "", ""), "abc");
  EXPECT_EQ(request_token("/ws", "Bearer  xyz ", ""), "xyz");
  EXPECT_EQ(request_token("/", "", "theme=dark; ethoarena_console=cookie123"), "cookie123");
  EXPECT_EQ(request_token("/?token=q", "Bearer b", "ethoarena_console=c"), "q");
  EXPECT_EQ(request_token("/", "Basic dXNlcg==", "other=1"), "");
  EXPECT_EQ(target_path("/api/state?token=x"), "/api/state");
}

TEST(ConsoleAccess, WithoutTokensEveryLocalClientIsTheOperator) {
  const auto id = authorize(std::nullopt, "");
  ASSERT_TRUE(id);
  EXPECT_EQ(id->role, Role::kOperator);
  const auto tokens = TokenTable::parse(kView + " viewer carol\n", "t");
  EXPECT_FALSE(authorize(tokens, ""));
  EXPECT_FALSE(authorize(tokens, "wrong-token-wrong-token"));
  EXPECT_EQ(authorize(tokens, kView)->name, "carol");
}

TEST(ConsoleAccess, NonLoopbackNeedsTokens) {
  EXPECT_NO_THROW(check_bind("127.0.0.1", false));
  EXPECT_NO_THROW(check_bind("::1", false));
  EXPECT_NO_THROW(check_bind("10.1.2.3", true));
  EXPECT_THROW(check_bind("0.0.0.0", false), Error);
  EXPECT_THROW(check_bind("10.1.2.3", false), Error);
}

TEST(ConsoleAccess, ListenAddresses) {
  const auto a = parse_listen_address("127.0.0.1:8080");
  EXPECT_EQ(a.host, "127.0.0.1");
  EXPECT_EQ(a.port, 8080);
  const auto b = parse_listen_address("[::1]:0");
  EXPECT_EQ(b.host, "::1");
  EXPECT_EQ(b.port, 0);
  for (const char* bad : {"8080", ":80", "host:", "host:99999", "host:80x", "[::1:80"})
    EXPECT_THROW((void)parse_listen_address(bad), Error) << bad;
}

}  // namespace
}  // namespace ethoarena::console
