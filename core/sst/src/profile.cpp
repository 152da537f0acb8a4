#include "ethoarena/sst/profile.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "ethoarena/common/error.hpp"
#include "ethoarena/common/key_value_text.hpp"
#include "ethoarena/common/printable.hpp"
#include "ethoarena/common/staged_output.hpp"
#include "ethoarena/common/text_lines.hpp"

namespace ethoarena::sst {

Profile Profile::parse(std::string_view text, const std::string& file) {
  static constexpr std::array<std::string_view, 5> kKeys = {"name", "description", "anxiety",
                                                            "acceptance", "attachment"};
  Profile p;
  p.file = file;
  std::optional<double> anx, acc, att;
  for (const KeyValueEntry& e : parse_key_values(text, file, kKeys, "profile")) {
    if (e.key == "name") {
      if (e.value.empty()) throw Error(ErrorCategory::kParse, e.where, "name needs a value");
      p.name = e.text();
    } else if (e.key == "description") {
      p.description = e.text();
    } else {
      (e.key == "anxiety" ? anx : e.key == "acceptance" ? acc : att) = e.number(0.0, 1.0);
    }
  }
  const SourceLocation end{file, std::max(line_count(text), 1), 0};
  if (!anx || !acc || !att) {
    throw Error(ErrorCategory::kParse, end, "profile needs anxiety, acceptance and attachment");
  }
  p.anxiety = *anx;
  p.acceptance = *acc;
  p.attachment = *att;
  return p;
}

Profile Profile::load(const std::filesystem::path& file) {
  return parse(read_file(file, kMaxProfileFileBytes), file.string());
}

void Profile::validate() const {
  for (const auto& [key, v] : {std::pair{"anxiety", anxiety}, std::pair{"acceptance", acceptance},
                               std::pair{"attachment", attachment}}) {
    if (!(v >= 0.0 && v <= 1.0)) {
      throw Error(ErrorCategory::kValidation, SourceLocation{file, 0, 0},
                  fmt::format("{} = {} is outside [0, 1]", key, v));
    }
  }
}

}  // namespace ethoarena::sst
