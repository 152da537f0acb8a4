#pragma once
/// @file
/// A dog profile: the three customisation factors of dissertation 5.4, each in [0, 1].
/// File format (one `key value` per line, `#` comments):
///
///     name        typical-secure
///     description A typical securely attached dog (Topál et al. 1998, cluster ...)
///     anxiety     0.3      # 0 calm … 1 nervous
///     acceptance  0.7      # 0 unfriendly … 1 friendly towards the stranger
///     attachment  0.8      # 0 weak … 1 strong attachment to the owner
///
/// All three factors are required, each key at most once; a value outside [0, 1] is an error
/// naming the file and line. Name and description hold no control characters; words of a bad
/// line are quoted escaped (ethoarena/common/printable.hpp). Files are at most
/// kMaxProfileFileBytes.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace ethoarena::sst {

/// Largest profile file Profile::load reads.
inline constexpr std::uintmax_t kMaxProfileFileBytes = 64u << 10;

struct Profile {
  std::string name = "unnamed";
  std::string description;
  double anxiety = 0.3;
  double acceptance = 0.7;
  double attachment = 0.8;
  std::string file;  ///< where it was loaded from (empty for built-in values)

  [[nodiscard]] static Profile parse(std::string_view text, const std::string& file);
  [[nodiscard]] static Profile load(const std::filesystem::path& file);
  /// Throws ethoarena::Error (kValidation) unless every factor lies in [0, 1].
  void validate() const;
};

}  // namespace ethoarena::sst
