#pragma once
/// @file
/// The run's options as component parameters: every home-care process declares the same ones and
/// derives the same RunOptions (and so the same scene, incident script and seeds) from them, as
/// `ethoarena homecare run` does from its command line.

#include <string>
#include <vector>

#include "ethoarena/homecare/monitoring_run.hpp"
#include "ethoarena/runtime/parameters.hpp"

namespace ethoarena::homecare_parts {

/// seed, days, duration, scene, model, incidents (comma-separated KIND@DAY:HH:MM[:SS][/ZONE]),
/// scripted, fail_beacons (comma-separated ids), outliers (-1: the default).
void declare_run_parameters(runtime::Parameters& params);
/// A comma-separated parameter as its items (empty items dropped).
[[nodiscard]] std::vector<std::string> comma_list(const std::string& text);
/// The checked options (Error kUsage naming the bad value).
[[nodiscard]] homecare::RunOptions run_options(const runtime::Parameters& params);

}  // namespace ethoarena::homecare_parts
