#pragma once
/// @file
/// SHA-256 (FIPS 180-4) of bytes and of files, as lower-case hex: the content hash reports record
/// for every input file (provenance.hpp). Small and dependency-free; tested against the FIPS
/// example vectors (tests/unit/common/sha256_test.cpp).

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace ethoarena {

/// Incremental SHA-256: update() any number of times, then hex() once.
class Sha256 {
 public:
  Sha256();
  void update(std::string_view bytes);
  /// The digest of everything given, as 64 lower-case hex digits. Ends the computation.
  [[nodiscard]] std::string hex();

 private:
  void block(const std::uint8_t* p);
  std::array<std::uint32_t, 8> h_;
  std::array<std::uint8_t, 64> buffer_{};
  std::size_t buffered_ = 0;
  std::uint64_t length_ = 0;  ///< bytes given so far
};

/// SHA-256 of `bytes` as hex.
[[nodiscard]] std::string sha256_hex(std::string_view bytes);
/// SHA-256 of a file's content as hex, read in blocks; throws ethoarena::Error (kIo) naming the
/// file when it cannot be read.
[[nodiscard]] std::string sha256_file(const std::filesystem::path& file);

}  // namespace ethoarena
