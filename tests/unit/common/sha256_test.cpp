// SHA-256 against the example vectors of FIPS 180-4 (NIST CSRC "Examples with intermediate
// values": "abc", the 448-bit two-block message) and the empty string, plus block-boundary
// splits: the digest must not depend on how the bytes are fed.
#include "ethoarena/common/sha256.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "ethoarena/common/error.hpp"

namespace ethoarena {
namespace {

TEST(Sha256, FipsExampleVectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  // One million 'a' (FIPS 180-2, Appendix B.3).
  EXPECT_EQ(sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, DigestDoesNotDependOnHowTheBytesAreFed) {
  std::string text;
  for (int i = 0; i < 300; ++i)
    text += static_cast<char>(i * 7);
  const std::string whole = sha256_hex(text);
  for (const std::size_t split : {1UL, 55UL, 56UL, 63UL, 64UL, 65UL, 128UL, 299UL}) {
    Sha256 h;
    h.update(std::string_view(text).substr(0, split));
    h.update(std::string_view(text).substr(split));
    EXPECT_EQ(h.hex(), whole) << split;
  }
}

TEST(Sha256, FileDigestEqualsTheBytesDigestAndAMissingFileIsAnIoError) {
  const auto file = std::filesystem::temp_directory_path() / "ethoarena-sha256-test.txt";
  std::ofstream(file, std::ios::binary) << "abc";
  EXPECT_EQ(sha256_file(file), sha256_hex("abc"));
  std::filesystem::remove(file);
  try {
    (void)sha256_file(file);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.category(), ErrorCategory::kIo);
  }
}

}  // namespace
}  // namespace ethoarena
