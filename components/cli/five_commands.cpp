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
  std::string obs;
  std::string output;
  bool json = false;
  bool weights = false;
};

void run_eval(const EvalArgs& a, Context& ctx) {
  const auto lrb = five::load_fll(a.rulebase);
  const auto x = parse_observation(a.obs);
  if (x.size() != lrb.inputs.size()) {
    throw Error(ErrorCategory::kUsage, fmt::format("--obs has {} values, {} has {} inputs ({})",
                                                   x.size(), a.rulebase, lrb.inputs.size(), [&] {
                                                     std::string n;
                                                     for (const auto& v : lrb.inputs) {
                                                       n += (n.empty() ? "" : ",") + v.name;
                                                     }
                                                     return n;
                                                   }()));
  }
  std::vector<std::size_t> outs;
  if (!a.output.empty()) {
    const auto o = lrb.output_index(a.output);
    if (!o) throw Error(ErrorCategory::kUsage, fmt::format("no output variable '{}'", a.output));
    outs.push_back(*o);
  } else {
    for (std::size_t o = 0; o < lrb.outputs.size(); ++o)
      outs.push_back(o);
  }
  nlohmann::json j;
  j["rulebase"] = a.rulebase;
  j["observation"] = nlohmann::json::array();
  for (const double v : x)
    j["observation"].push_back(number(v));
  j["outputs"] = nlohmann::json::array();
  for (const std::size_t o : outs) {
    const auto reasoner = lrb.compile(o);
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
      for (std::size_t k = 0; k < w.size(); ++k) {
        jo["weights"].push_back({{"rule", k + 1}, {"line", lines[k]}, {"weight", number(w[k])}});
        if (!a.json) {
          std::printf("  rule %zu (line %d): %s\n", k + 1, lines[k],
                      fmt::format("{}", w[k]).c_str());
        }
      }
    }
    j["outputs"].push_back(std::move(jo));
  }
  if (a.json) std::printf("%s\n", j.dump(2).c_str());
  ctx.exit_code = exit_code::kOk;
}

}  // namespace

void add_five_commands(CLI::App& app, Context& context) {
  auto* five = app.add_subcommand("five", "FIVE fuzzy rule interpolation (core/five)");
  five->require_subcommand(1);

  auto eval_args = std::make_shared<EvalArgs>();
  auto* eval = five->add_subcommand("eval", "Conclusion of an FLL rule base for one observation");
  eval->add_option("--rulebase", eval_args->rulebase, "FLL rule base")->required();
  eval->add_option("--obs", eval_args->obs, "Observation v1,v2,... (nan = don't care)")->required();
  eval->add_option("--output", eval_args->output, "Only this output variable");
  eval->add_flag("--json", eval_args->json, "Print JSON");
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
    const auto files = five::write_partition_plots(five::load_fll(*plot_rb), *plot_out, policy);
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
