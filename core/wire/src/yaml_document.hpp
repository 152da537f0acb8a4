#pragma once
// The positioning system's YAML files (tag map, calibration): one document, its syntax errors as
// ethoarena::Error (kParse) at file:line:col. Internal to core/wire.
#include <yaml-cpp/yaml.h>

#include <string>

#include "ethoarena/common/error.hpp"

namespace ethoarena::wire::detail {

inline YAML::Node load_yaml_document(const std::string& text, const std::string& name) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error(ErrorCategory::kParse, SourceLocation{name, e.mark.line + 1, e.mark.column + 1},
                e.msg);
  }
}

}  // namespace ethoarena::wire::detail
