// `ethoarena five eval|plot|bench`: thin wrappers over core/five.
#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_context.hpp"
#include "ethoarena/common/error.hpp"
#include "ethoarena/five/bench.hpp"
#include "ethoarena/five/linguistic.hpp"
#include "ethoarena/five/plot.hpp"
#include "ethoarena/five/rule_table.hpp"
#include "ethoarena/friq/bench.hpp"

namespace ethoarena::cli {

namespace {

std::vector<double> parse_observation(const std::string& text) {
  std::vector<double> x;
  std::size_t pos = 0;
  while (true) {
    const std::size_t end = std::min(text.find(',', pos), text.size());
    std::string_view f(text.data() + pos, end - pos);
    while (!f.empty() && f.front() == ' ')
      f.remove_prefix(1);
    while (!f.empty() && f.back() == ' ')
      f.remove_suffix(1);
    double v = 0;
    if (f == "nan" || f == "NaN" || f == "x" || f == "-") {
      v = std::numeric_limits<double>::quiet_NaN();
    } else {
      if (!f.empty() && f.front() == '+') f.remove_prefix(1);
      const auto r = std::from_chars(f.data(), f.data() + f.size(), v);
      if (f.empty() || r.ec != std::errc() || r.ptr != f.data() + f.size()) {
        throw Error(
            ErrorCategory::kUsage,
            fmt::format("--obs: value {} is '{}', expected a number or nan", x.size() + 1, f));
      }
    }
    x.push_back(v);
    if (end == text.size()) break;
    pos = end + 1;
  }
  return x;
}

nlohmann::json number(double v) {
  return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v);
}

struct EvalArgs {
  std::string rulebase;
  std::vector<std::string> obs;
  std::string obs_file;
  std::string output;
  bool json = false;
  bool csv = false;
  bool weights = false;
};

std::string input_names(const five::LinguisticRuleBase& lrb) {
  std::string n;
  for (const auto& v : lrb.inputs)
    n += (n.empty() ? "" : ",") + v.name;
  return n;
}

// The observations of --obs (each one observation) and --obs-file (one per row; a header of
// input names may give the columns in any order).
std::vector<std::vector<double>> observations(const EvalArgs& a,
                                              const five::LinguisticRuleBase& lrb) {
  std::vector<std::vector<double>> xs;
  for (const auto& text : a.obs) {
    auto x = parse_observation(text);
    if (x.size() != lrb.inputs.size()) {
      throw Error(ErrorCategory::kUsage,
                  fmt::format("--obs '{}' has {} values, {} has {} inputs ({})", text, x.size(),
                              a.rulebase, lrb.inputs.size(), input_names(lrb)));
    }
    xs.push_back(std::move(x));
  }
  if (!a.obs_file.empty()) {
    const auto table = five::load_observation_table(a.obs_file, lrb.inputs.size());
    std::vector<std::size_t> column_of(lrb.inputs.size());
    for (std::size_t i = 0; i < column_of.size(); ++i)
      column_of[i] = i;
    if (!table.names.empty()) {
      for (std::size_t c = 0; c < table.names.size(); ++c) {
        const auto i = lrb.input_index(table.names[c]);
        if (!i) {
          throw Error(ErrorCategory::kValidation, SourceLocation{a.obs_file, 1, 0},
                      fmt::format("column '{}' is not an input of {} ({})", table.names[c],
                                  a.rulebase, input_names(lrb)));
        }
        column_of[*i] = c;
      }
      for (std::size_t c = 0; c < table.names.size(); ++c) {
        for (std::size_t d = c + 1; d < table.names.size(); ++d) {
          if (table.names[c] == table.names[d]) {
            throw Error(ErrorCategory::kValidation, SourceLocation{a.obs_file, 1, 0},
                        fmt::format("column '{}' appears twice", table.names[c]));
          }
        }
      }
    }
    for (std::size_t r = 0; r < table.rows(); ++r) {
      std::vector<double> x(lrb.inputs.size());
      for (std::size_t i = 0; i < x.size(); ++i)
        x[i] = table.at(r, column_of[i]);
      xs.push_back(std::move(x));
    }
  }
  if (xs.empty()) throw Error(ErrorCategory::kUsage, "give --obs or --obs-file");
  return xs;
}

std::string csv_number(double v) {
  return std::isnan(v) ? std::string("nan") : fmt::format("{}", v);
}

void run_eval(const EvalArgs& a, Context& ctx) {
  const auto lrb = five::load_fll(a.rulebase);
  if (!ctx.quiet() && !lrb.ignored_settings.empty())
    std::fprintf(stderr, "warning: %s\n", lrb.ignored_settings_warning().c_str());
  const auto xs = observations(a, lrb);
  std::vector<std::size_t> outs;
  if (!a.output.empty()) {
    const auto o = lrb.output_index(a.output);
    if (!o) throw Error(ErrorCategory::kUsage, fmt::format("no output variable '{}'", a.output));
    outs.push_back(*o);
  } else {
    for (std::size_t o = 0; o < lrb.outputs.size(); ++o)
      outs.push_back(o);
  }
  const bool csv = a.csv || (xs.size() > 1 && !a.json);
  if (a.weights && (xs.size() > 1 || csv)) {
    throw Error(ErrorCategory::kUsage, "--weights needs a single observation and no --csv");
  }
  if (a.json && a.csv) throw Error(ErrorCategory::kUsage, "--json and --csv exclude each other");
  std::vector<five::Reasoner> reasoners;
  for (const std::size_t o : outs)
    reasoners.push_back(lrb.compile(o));
  if (csv) {
    std::string out;
    for (const auto& v : lrb.inputs)
      out += v.name + ",";
    for (std::size_t k = 0; k < outs.size(); ++k)
      out += lrb.outputs[outs[k]].name + (k + 1 < outs.size() ? "," : "\n");
    for (const auto& x : xs) {
      for (const double v : x)
        out += csv_number(v) + ",";
      for (std::size_t k = 0; k < outs.size(); ++k)
        out += csv_number(reasoners[k].conclude(x)) + (k + 1 < outs.size() ? "," : "\n");
    }
    std::fwrite(out.data(), 1, out.size(), stdout);
    ctx.exit_code = exit_code::kOk;
    return;
  }
  nlohmann::json all = nlohmann::json::array();
  for (const auto& x : xs) {
    nlohmann::json j;
    j["rulebase"] = a.rulebase;
    j["observation"] = nlohmann::json::array();
    for (const double v : x)
      j["observation"].push_back(number(v));
    j["outputs"] = nlohmann::json::array();
    for (std::size_t k = 0; k < outs.size(); ++k) {
      const std::size_t o = outs[k];
      const auto& reasoner = reasoners[k];
      const double y = reasoner.conclude(x);
      nlohmann::json jo{{"name", lrb.outputs[o].name}, {"value", number(y)}};
      if (!a.json)
        std::printf("%s = %s\n", lrb.outputs[o].name.c_str(), fmt::format("{}", y).c_str());
      if (a.weights) {
        const auto w = reasoner.weights(x);
        // The rules of this output in file order (the compiled rule base keeps that order).
        std::vector<int> lines;
        for (const auto& r : lrb.rules) {
          if (o < r.consequents.size() && r.consequents[o]) lines.push_back(r.where.line);
        }
        jo["weights"] = nlohmann::json::array();
        for (std::size_t q = 0; q < w.size(); ++q) {
          jo["weights"].push_back({{"rule", q + 1}, {"line", lines[q]}, {"weight", number(w[q])}});
          if (!a.json) {
            std::printf("  rule %zu (line %d): %s\n", q + 1, lines[q],
                        fmt::format("{}", w[q]).c_str());
          }
        }
      }
      j["outputs"].push_back(std::move(jo));
    }
    all.push_back(std::move(j));
  }
  if (a.json) std::printf("%s\n", (xs.size() == 1 ? all[0] : all).dump(2).c_str());
  ctx.exit_code = exit_code::kOk;
}

}  // namespace

void add_five_commands(CLI::App& app, Context& context) {
  auto* five = app.add_subcommand("five", "FIVE fuzzy rule interpolation (core/five)");
  five->require_subcommand(1);

  auto eval_args = std::make_shared<EvalArgs>();
  auto* eval =
      five->add_subcommand("eval", "Conclusions of an FLL rule base for one or more observations");
  eval->add_option("--rulebase", eval_args->rulebase, "FLL rule base")->required();
  eval->add_option("--obs", eval_args->obs,
                   "Observation v1,v2,... (nan = don't care); repeat for several")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  eval->add_option("--obs-file", eval_args->obs_file,
                   "Observations, one per line (CSV or blank-separated; optional header of input "
                   "names in any order)");
  eval->add_option("--output", eval_args->output, "Only this output variable");
  eval->add_flag("--json", eval_args->json, "Print JSON (an array for several observations)");
  eval->add_flag("--csv", eval_args->csv,
                 "Print CSV: inputs then outputs (the default for several observations)");
  eval->add_flag("--weights", eval_args->weights, "Also print the rule weights dy/dq_k");
  eval->callback([eval_args, &context] { run_eval(*eval_args, context); });

  auto plot_rb = std::make_shared<std::string>();
  auto plot_out = std::make_shared<std::string>();
  auto plot_force = std::make_shared<bool>(false);
  auto* plot = five->add_subcommand(
      "plot", "Per variable: partition, scaling function and reconstructed partition (SVG)");
  plot->add_option("--rulebase", *plot_rb, "FLL rule base")->required();
  plot->add_option("--out", *plot_out, "Output directory (complete or absent)")->required();
  add_force_flag(*plot, *plot_force);
  plot->callback([plot_rb, plot_out, plot_force, &context] {
    const OutputPolicy policy = checked_output(*plot_out, "five plot", *plot_force);
    const auto lrb = five::load_fll(*plot_rb);
    if (!context.quiet() && !lrb.ignored_settings.empty())
      std::fprintf(stderr, "warning: %s\n", lrb.ignored_settings_warning().c_str());
    const auto files = five::write_partition_plots(lrb, *plot_out, policy);
    if (!context.quiet()) {
      for (const auto& f : files)
        std::printf("%s\n", f.string().c_str());
    }
    context.exit_code = exit_code::kOk;
  });

  auto quick = std::make_shared<bool>(false);
  auto no_scaling = std::make_shared<bool>(false);
  auto* bench = five->add_subcommand("bench", "Print the FIVE benchmark table (docs/perf.md)");
  bench->add_flag("--quick", *quick, "Shorter measurements, no scaling table");
  bench->add_flag("--no-scaling", *no_scaling, "Skip the rules x dims scaling table");
  bench->callback([quick, no_scaling, &context] {
    five::bench::Options o;
    if (*quick) {
      o.min_seconds = 0.02;
      o.scaling = false;
    }
    if (*no_scaling) o.scaling = false;
    // The cart-pole rows (friq::QModel on FIVE's kernels) first, then FIVE's own.
    auto rows = friq::bench::run(o);
    for (auto& row : five::bench::run(o))
      rows.push_back(std::move(row));
    std::printf("%s", five::bench::format(rows).c_str());
    context.exit_code = exit_code::kOk;
  });
}

}  // namespace ethoarena::cli
