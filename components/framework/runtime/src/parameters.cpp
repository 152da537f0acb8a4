#include "ethoarena/runtime/parameters.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

namespace ethoarena::runtime {
namespace {

std::string type_name(const ParameterValue& v) {
  switch (v.index()) {
    case 0:
      return "a boolean (true/false)";
    case 1:
      return "an integer";
    case 2:
      return "a number";
    default:
      return "a string";
  }
}

std::optional<ParameterValue> convert(const ParameterValue& like, std::string_view text) {
  switch (like.index()) {
    case 0:
      if (text == "true" || text == "1" || text == "yes" || text == "on")
        return ParameterValue(true);
      if (text == "false" || text == "0" || text == "no" || text == "off")
        return ParameterValue(false);
      return std::nullopt;
    case 1: {
      std::int64_t v = 0;
      const auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
      if (ec != std::errc() || p != text.data() + text.size() || text.empty()) return std::nullopt;
      return ParameterValue(v);
    }
    case 2: {
      double v = 0;
      const auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
      if (ec != std::errc() || p != text.data() + text.size() || text.empty() ||
          !std::isfinite(v)) {
        return std::nullopt;
      }
      return ParameterValue(v);
    }
    default:
      return ParameterValue(std::string(text));
  }
}

}  // namespace

void Parameters::declare_value(const std::string& name, ParameterValue value,
                               std::string description) {
  if (name.empty()) throw Error(ErrorCategory::kValidation, "parameter name must not be empty");
  if (!entries_.emplace(name, ParameterInfo{std::move(value), std::move(description)}).second) {
    throw Error(ErrorCategory::kValidation, fmt::format("parameter '{}' declared twice", name));
  }
}
void Parameters::declare(const std::string& name, bool value, std::string d) {
  declare_value(name, value, std::move(d));
}
void Parameters::declare(const std::string& name, std::int64_t value, std::string d) {
  declare_value(name, value, std::move(d));
}
void Parameters::declare(const std::string& name, double value, std::string d) {
  declare_value(name, value, std::move(d));
}
void Parameters::declare(const std::string& name, std::string value, std::string d) {
  declare_value(name, std::move(value), std::move(d));
}

std::vector<std::string> Parameters::names() const {
  std::vector<std::string> out;
  for (const auto& [k, v] : entries_)
    out.push_back(k);
  return out;
}

void Parameters::set(const std::string& name, std::string_view text, const std::string& source,
                     const SourceLocation& where) {
  const auto it = entries_.find(name);
  if (it == entries_.end()) {
    const std::string known =
        names().empty() ? std::string("none") : fmt::format("{}", fmt::join(names(), ", "));
    const std::string msg = fmt::format("unknown parameter '{}' (known: {})", name, known);
    if (where.file.empty()) throw Error(ErrorCategory::kValidation, msg);
    throw Error(ErrorCategory::kValidation, where, msg);
  }
  auto value = convert(it->second.value, text);
  if (!value) {
    const std::string msg =
        fmt::format("parameter '{}' must be {}, got '{}'", name, type_name(it->second.value), text);
    if (where.file.empty()) throw Error(ErrorCategory::kValidation, msg);
    throw Error(ErrorCategory::kValidation, where, msg);
  }
  it->second.value = std::move(*value);
  it->second.source = source;
}

void Parameters::set_assignment(std::string_view assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw Error(ErrorCategory::kUsage,
                fmt::format("--param expects key=value, got '{}'", assignment));
  }
  set(std::string(assignment.substr(0, eq)), assignment.substr(eq + 1), "--param");
}

namespace {
void load_node(Parameters& params, const YAML::Node& node, const std::string& prefix,
               const std::string& file) {
  for (const auto& kv : node) {
    const YAML::Mark mark = kv.first.Mark();
    const SourceLocation where{file, mark.line + 1, mark.column + 1};
    if (!kv.first.IsScalar())
      throw Error(ErrorCategory::kParse, where, "parameter names must be scalars");
    const std::string key = prefix.empty() ? kv.first.Scalar() : prefix + "." + kv.first.Scalar();
    if (kv.second.IsMap()) {
      load_node(params, kv.second, key, file);
    } else if (kv.second.IsScalar()) {
      params.set(key, kv.second.Scalar(), fmt::format("{}:{}", file, mark.line + 1), where);
    } else if (kv.second.IsNull()) {
      throw Error(ErrorCategory::kValidation, where,
                  fmt::format("parameter '{}' has no value", key));
    } else {
      throw Error(ErrorCategory::kValidation, where,
                  fmt::format("parameter '{}' must be a scalar, not a list", key));
    }
  }
}
}  // namespace

void Parameters::load_yaml_text(const std::string& text, const std::string& file_name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error(ErrorCategory::kParse,
                SourceLocation{file_name, e.mark.line + 1, e.mark.column + 1}, e.msg);
  }
  if (root.IsNull()) return;  // an empty file sets nothing
  if (!root.IsMap()) {
    throw Error(ErrorCategory::kParse,
                SourceLocation{file_name, root.Mark().line + 1, root.Mark().column + 1},
                "expected a mapping of parameter: value");
  }
  load_node(*this, root, "", file_name);
}

void Parameters::load_yaml_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(ErrorCategory::kIo, SourceLocation{path}, "cannot read parameter file");
  std::ostringstream text;
  text << in.rdbuf();
  load_yaml_text(text.str(), path);
}

const ParameterInfo& Parameters::at(const std::string& name) const {
  const auto it = entries_.find(name);
  if (it == entries_.end())
    throw Error(ErrorCategory::kValidation, fmt::format("parameter '{}' was not declared", name));
  return it->second;
}

bool Parameters::get_bool(const std::string& name) const {
  const auto& v = at(name).value;
  if (const auto* b = std::get_if<bool>(&v)) return *b;
  throw Error(ErrorCategory::kValidation, fmt::format("parameter '{}' is not a boolean", name));
}
std::int64_t Parameters::get_int(const std::string& name) const {
  const auto& v = at(name).value;
  if (const auto* i = std::get_if<std::int64_t>(&v)) return *i;
  throw Error(ErrorCategory::kValidation, fmt::format("parameter '{}' is not an integer", name));
}
double Parameters::get_double(const std::string& name) const {
  const auto& v = at(name).value;
  if (const auto* d = std::get_if<double>(&v)) return *d;
  if (const auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
  throw Error(ErrorCategory::kValidation, fmt::format("parameter '{}' is not a number", name));
}
const std::string& Parameters::get_string(const std::string& name) const {
  const auto& v = at(name).value;
  if (const auto* s = std::get_if<std::string>(&v)) return *s;
  throw Error(ErrorCategory::kValidation, fmt::format("parameter '{}' is not a string", name));
}

std::string Parameters::to_text(const ParameterValue& value) {
  switch (value.index()) {
    case 0:
      return std::get<bool>(value) ? "true" : "false";
    case 1:
      return std::to_string(std::get<std::int64_t>(value));
    case 2:
      return fmt::format("{}", std::get<double>(value));
    default:
      return std::get<std::string>(value);
  }
}

std::string Parameters::dump() const {
  std::string out;
  for (const auto& [name, info] : entries_)
    out += fmt::format("  {} = {}  ({})\n", name, to_text(info.value), info.source);
  return out;
}

}  // namespace ethoarena::runtime
