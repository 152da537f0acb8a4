#include "ethoarena/sst/profile.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>

#include "ethoarena/common/error.hpp"
#include "ethoarena/common/printable.hpp"
#include "ethoarena/common/staged_output.hpp"

namespace ethoarena::sst {

Profile Profile::parse(std::string_view text, const std::string& file) {
  Profile p;
  p.file = file;
  std::optional<double> anx, acc, att;
  std::map<std::string, int> first_line;  // of each key given
  std::istringstream in{std::string(text)};
  int line_no = 0;
  for (std::string raw; std::getline(in, raw);) {
    ++line_no;
    std::string_view line = raw;
    if (const auto h = line.find('#'); h != std::string_view::npos) line = line.substr(0, h);
    std::istringstream words{std::string(line)};
    std::string key;
    if (!(words >> key)) continue;
    std::string rest;
    std::getline(words, rest);
    const auto first = rest.find_first_not_of(" \t");
    rest = first == std::string::npos
               ? ""
               : rest.substr(first, rest.find_last_not_of(" \t\r") - first + 1);
    const SourceLocation where{file, line_no, 0};
    const auto text_value = [&](const char* what) {
      if (printable(rest, rest.size()) != rest) {
        throw Error(ErrorCategory::kParse, where,
                    fmt::format("{} '{}' holds control characters or invalid UTF-8", what,
                                printable(rest)));
      }
      return rest;
    };
    const bool known = key == "name" || key == "description" || key == "anxiety" ||
                       key == "acceptance" || key == "attachment";
    if (known) {
      if (const auto [it, fresh] = first_line.emplace(key, line_no); !fresh) {
        throw Error(ErrorCategory::kParse, where,
                    fmt::format("duplicate key '{}' (first given on line {})", key, it->second));
      }
    }
    if (key == "name") {
      if (rest.empty()) throw Error(ErrorCategory::kParse, where, "name needs a value");
      p.name = text_value("name");
    } else if (key == "description") {
      p.description = text_value("description");
    } else if (key == "anxiety" || key == "acceptance" || key == "attachment") {
      double v = 0;
      const auto [ptr, ec] = std::from_chars(rest.data(), rest.data() + rest.size(), v);
      if (ec != std::errc() || ptr != rest.data() + rest.size() || rest.empty()) {
        throw Error(ErrorCategory::kParse, where,
                    fmt::format("{} needs a number, got '{}'", key, printable(rest)));
      }
      if (!(v >= 0.0 && v <= 1.0)) {
        throw Error(ErrorCategory::kValidation, where,
                    fmt::format("{} = {} is outside [0, 1]", key, rest));
      }
      (key == "anxiety" ? anx : key == "acceptance" ? acc : att) = v;
    } else {
      throw Error(ErrorCategory::kParse, where,
                  fmt::format("unknown profile key '{}' (expected name, description, anxiety, "
                              "acceptance or attachment)",
                              printable(key)));
    }
  }
  const SourceLocation end{file, std::max(line_no, 1), 0};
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
