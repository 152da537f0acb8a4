// ethoarena: one command-line entry point with subcommands (like `ros2`).
#include <cstdio>
#include <exception>

#include "cli_context.hpp"
#include "ethoarena/common/error.hpp"

int main(int argc, char** argv) {
  using namespace ethoarena;
  CLI::App app{"ethoarena: fuzzy rule interpolation, FRIQ-learning and the Strange Situation Test"};
  app.set_version_flag("--version", ETHOARENA_VERSION);
  app.require_subcommand(1);
  cli::Context context;
  app.add_flag_callback("-q,--quiet", [&] { context.verbosity = -1; }, "Print only results and errors");
  app.add_flag_function("-v,--verbose", [&](std::int64_t n) { context.verbosity = static_cast<int>(n); },
                        "Print more (repeatable)");
  app.fallthrough();

  cli::add_runtime_commands(app, context);
  cli::add_launch_commands(app, context);
  cli::add_five_commands(app, context);
  cli::add_friq_commands(app, context);
  cli::add_sst_commands(app, context);
  cli::add_system_commands(app, context);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const Error& e) {
    std::fprintf(stderr, "ethoarena: %s\n", e.what());
    return exit_code_for(e.category());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ethoarena: error: %s\n", e.what());
    return exit_code::kSoftware;
  }
  return context.exit_code;
}
