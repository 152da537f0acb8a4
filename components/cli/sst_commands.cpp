// Registration of the `ethoarena` verbs of this area. Owned by the area; see cli_context.hpp.
#include "cli_context.hpp"

namespace ethoarena::cli {

void add_sst_commands(CLI::App& /*app*/, Context& /*context*/) {}

}  // namespace ethoarena::cli
