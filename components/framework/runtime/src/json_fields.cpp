#include "ethoarena/runtime/json_fields.hpp"

#include <fmt/format.h>

#include "ethoarena/common/error.hpp"

namespace ethoarena::runtime {

void json_field_error(const std::string& path, const std::string& what) {
  throw Error(ErrorCategory::kParse,
              path.empty() ? "sample: " + what : fmt::format("field '{}': {}", path, what));
}

std::string json_kind(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null:
      return "null";
    case nlohmann::json::value_t::object:
      return "an object";
    case nlohmann::json::value_t::array:
      return "an array";
    case nlohmann::json::value_t::string: {
      const auto& s = j.get_ref<const std::string&>();
      return s.size() <= 40 ? fmt::format("a string (\"{}\")", s) : "a string";
    }
    case nlohmann::json::value_t::boolean:
      return j.get<bool>() ? "true" : "false";
    case nlohmann::json::value_t::number_float:
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
      return "a number (" + j.dump() + ")";
    default:
      return "a value of another kind";
  }
}

std::string json_path(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : fmt::format("{}.{}", path, key);
}

nlohmann::json parse_bounded_json(std::string_view text, const std::string& where,
                                  std::size_t max_bytes, int max_depth) {
  if (text.size() > max_bytes)
    throw Error(ErrorCategory::kParse, fmt::format("{}: {} bytes of JSON, at most {} accepted",
                                                   where, text.size(), max_bytes));
  // The callback sees every value as it starts: deeper nesting than max_depth is refused before
  // it is built (nlohmann's parser itself does not recurse).
  const nlohmann::json::parser_callback_t depth_limit =
      [&](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
        if (depth > max_depth)
          throw Error(ErrorCategory::kParse,
                      fmt::format("{}: JSON nested deeper than {} levels", where, max_depth));
        return true;
      };
  try {
    return nlohmann::json::parse(text.begin(), text.end(), depth_limit);
  } catch (const nlohmann::json::exception& e) {
    // e.g. "[json.exception.parse_error.101] parse error at line 1, column 7: syntax error …"
    std::string what = e.what();
    if (const auto at = what.find("] "); at != std::string::npos) what = what.substr(at + 2);
    throw Error(ErrorCategory::kParse, fmt::format("{}: {}", where, what));
  }
}

}  // namespace ethoarena::runtime
