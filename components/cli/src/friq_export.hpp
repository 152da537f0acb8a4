#pragma once
/// @file
/// `ethoarena friq export`: a learned rule base as an FLL behaviour component (core/behaviours),
/// and the registration of the SST learning environments in the friq registry.

#include <CLI/CLI.hpp>

#include "cli_context.hpp"

namespace ethoarena::cli {

/// Registers the SST learning environments (so every `friq` verb knows them) and adds `export`
/// under `friq`.
void add_friq_export_command(CLI::App& friq, Context& context);

}  // namespace ethoarena::cli
