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
  cli::add_sst_bench_command(app, context);
  cli::add_homecare_commands(app, context);
  cli::add_system_commands(app, context);
  cli::add_security_commands(app, context);

  // An unknown verb is a usage error even when --help follows it (CLI11 would print the main help
  // and exit 0 for `ethoarena security --help`).
  const auto known_verb = [&app](const char* word) {
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
      if (sub->check_name(word)) return true;
    }
    return false;
  };
  if (argc > 1 && argv[1][0] != '-' && !known_verb(argv[1])) {
    std::fprintf(stderr, "ethoarena: unknown verb '%s' (`ethoarena --help` lists them)\n", argv[1]);
    return exit_code::kUsage;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 prints the message (or the help) and returns its own codes (105–114 for parse
    // errors); the README's convention is 0 for --help/--version and 2 for every usage error.
    return app.exit(e) == 0 ? exit_code::kOk : exit_code::kUsage;
  } catch (const Error& e) {
    std::fprintf(stderr, "ethoarena: %s\n", e.what());
    return exit_code_for(e.category());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ethoarena: error: %s\n", e.what());
    return exit_code::kSoftware;
  }
  return context.exit_code;
}
