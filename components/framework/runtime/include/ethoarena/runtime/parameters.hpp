#pragma once
/// @file
/// Component parameters: declared by the component (name, default, description), set from
/// `--params FILE.yaml` and then `--param key=value` (later wins). Setting a parameter that was not
/// declared is an error naming the known ones; a YAML error names file:line:col.

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "ethoarena/common/error.hpp"

namespace ethoarena::runtime {

using ParameterValue = std::variant<bool, std::int64_t, double, std::string>;

struct ParameterInfo {
  ParameterValue value;
  std::string description;
  std::string source = "default";  ///< "default", "FILE:line", "--param"
};

class Parameters {
 public:
  /// Declares a parameter and its default (its type is the default's type). Re-declaring throws.
  void declare(const std::string& name, bool value, std::string description = {});
  void declare(const std::string& name, std::int64_t value, std::string description = {});
  void declare(const std::string& name, int value, std::string description = {}) {
    declare(name, static_cast<std::int64_t>(value), std::move(description));
  }
  void declare(const std::string& name, double value, std::string description = {});
  void declare(const std::string& name, std::string value, std::string description = {});
  void declare(const std::string& name, const char* value, std::string description = {}) {
    declare(name, std::string(value), std::move(description));
  }

  /// Sets a declared parameter from text, converted to its declared type. Throws Error(kValidation)
  /// for an unknown name or a value of the wrong type; `where` is prefixed to the message.
  void set(const std::string& name, std::string_view text, const std::string& source = "--param",
           const SourceLocation& where = {});
  /// Parses "key=value" (as given to --param).
  void set_assignment(std::string_view assignment);
  /// Loads a YAML mapping (nested mappings flatten to dotted names: `a: {b: 1}` sets `a.b`).
  void load_yaml_file(const std::string& path);
  void load_yaml_text(const std::string& text, const std::string& file_name = "<yaml>");

  [[nodiscard]] bool contains(const std::string& name) const { return entries_.count(name) != 0; }
  [[nodiscard]] bool get_bool(const std::string& name) const;
  [[nodiscard]] std::int64_t get_int(const std::string& name) const;
  [[nodiscard]] double get_double(const std::string& name) const;  ///< ints convert
  [[nodiscard]] const std::string& get_string(const std::string& name) const;

  [[nodiscard]] const std::map<std::string, ParameterInfo>& entries() const noexcept {
    return entries_;
  }
  [[nodiscard]] std::vector<std::string> names() const;
  /// "name = value  (source)" lines, for printing at start.
  [[nodiscard]] std::string dump() const;
  /// Text form of a value ("true", "42", "0.5", "text").
  [[nodiscard]] static std::string to_text(const ParameterValue& value);

 private:
  const ParameterInfo& at(const std::string& name) const;
  void declare_value(const std::string& name, ParameterValue value, std::string description);
  std::map<std::string, ParameterInfo> entries_;
};

}  // namespace ethoarena::runtime
