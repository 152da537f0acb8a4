// ethoarena._core.friq: the registered environments (step by step, for the Gymnasium wrapper in
// python/ethoarena/friq.py) and FRIQ train/reduce/evaluate with numpy rule bases.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "ethoarena/common/error.hpp"
#include "ethoarena/friq/hyperparameters.hpp"
#include "ethoarena/friq/learner.hpp"
#include "ethoarena/friq/reduction.hpp"
#include "ethoarena/friq/registry.hpp"

namespace py = pybind11;

namespace ethoarena::python {

namespace {

using namespace ethoarena::friq;
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

py::array_t<double> vector_array(const std::vector<double>& v) {
  return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
}

py::dict info_dict(const Info& info) {
  py::dict d;
  for (const auto& [k, v] : info)
    d[py::str(k)] = v;
  return d;
}

// One environment of the registry, with its TimeLimit (registry.hpp make_env).
class Env {
 public:
  explicit Env(const std::string& id) : spec_(env_spec(id)), env_(make_env(id)) {}
  py::tuple reset(std::optional<std::uint64_t> seed) {
    const ResetResult r = env_->reset(seed);
    return py::make_tuple(vector_array(r.observation), info_dict(r.info));
  }
  py::tuple step(std::int64_t action) {
    const StepResult r = env_->step(action);
    return py::make_tuple(vector_array(r.observation), r.reward, r.terminated, r.truncated,
                          info_dict(r.info));
  }
  [[nodiscard]] std::int64_t action_n() const { return env_->action_space().n; }
  [[nodiscard]] std::int64_t action_start() const { return env_->action_space().start; }
  [[nodiscard]] py::array_t<double> low() const {
    return vector_array(env_->observation_space().low);
  }
  [[nodiscard]] py::array_t<double> high() const {
    return vector_array(env_->observation_space().high);
  }
  [[nodiscard]] std::string id() const { return std::string(spec_.id); }
  [[nodiscard]] std::optional<std::size_t> max_episode_steps() const {
    return spec_.max_episode_steps;
  }
  [[nodiscard]] std::optional<double> reward_threshold() const { return spec_.reward_threshold; }

 private:
  const EnvSpec& spec_;
  std::unique_ptr<Environment> env_;
};

py::array_t<double> rules_array(const RuleBase& rules) {
  const std::size_t cols = rules.antecedent_count() + 1;
  py::array_t<double> a({static_cast<py::ssize_t>(rules.size()), static_cast<py::ssize_t>(cols)});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t k = 0; k < rules.size(); ++k) {
    const auto ante = rules.antecedents(k);
    for (std::size_t d = 0; d < ante.size(); ++d)
      m(static_cast<py::ssize_t>(k), static_cast<py::ssize_t>(d)) = ante[d];
    m(static_cast<py::ssize_t>(k), static_cast<py::ssize_t>(cols - 1)) = rules.q(k);
  }
  return a;
}

RuleBase rule_base_of(const Array& a, const Problem& problem) {
  const std::size_t cols = problem.antecedent_count() + 1;
  if (a.ndim() != 2 || static_cast<std::size_t>(a.shape(1)) != cols) {
    throw Error(ErrorCategory::kValidation, "a " + problem.name +
                                                " rule base is an array of shape (rules, " +
                                                std::to_string(cols) + "): antecedents then q");
  }
  RuleBase rules(cols - 1);
  for (py::ssize_t k = 0; k < a.shape(0); ++k)
    rules.append(std::span<const double>(a.data(k, 0), cols - 1), *a.data(k, cols - 1));
  return rules;
}

// One row of N numbers per record: the episode and evaluation logs as 2-D arrays.
template <std::size_t N, class Record, class Fields>
py::array_t<double> table(const std::vector<Record>& records, Fields fields) {
  py::array_t<double> a({static_cast<py::ssize_t>(records.size()), static_cast<py::ssize_t>(N)});
  auto m = a.mutable_unchecked<2>();
  for (std::size_t i = 0; i < records.size(); ++i) {
    const std::array<double, N> row = fields(records[i]);
    for (std::size_t c = 0; c < N; ++c)
      m(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(c)) = row[c];
  }
  return a;
}

std::vector<std::string> columns(const Problem& problem) {
  std::vector<std::string> c;
  for (std::size_t d = 0; d < problem.antecedent_count(); ++d)
    c.push_back(problem.dimension(d).name);
  c.emplace_back("q");
  return c;
}

py::dict train(const std::string& env, std::optional<std::size_t> episodes, bool stop,
               const std::map<std::string, std::string>& hyperparameters) {
  Problem problem = make_problem(env);
  LearnerOptions options;
  for (const auto& [k, v] : hyperparameters)
    set_hyperparameter(problem.parameters, options, k, v);
  if (episodes) options.max_episodes = *episodes;
  options.stop_on_convergence = stop;
  ConstructionResult result;
  {
    py::gil_scoped_release release;
    FriqLearner learner(problem, options);
    result = learner.construct();
  }
  auto log = table<4>(result.episodes, [](const EpisodeRecord& e) {
    return std::array<double, 4>{double(e.episode), double(e.steps), e.reward, double(e.rules)};
  });
  py::dict d;
  d["rules"] = rules_array(result.rules);
  d["columns"] = columns(problem);
  d["episodes"] = std::move(log);
  d["episode_columns"] = std::vector<std::string>{"episode", "steps", "reward", "rules"};
  d["converged"] = result.converged;
  d["converged_episode"] = result.converged_episode;
  d["total_steps"] = result.total_steps;
  return d;
}

py::dict reduce(const std::string& env, const Array& rules, const std::string& strategy,
                double tolerance) {
  const Problem problem = make_problem(env);
  const RuleBase base = rule_base_of(rules, problem);
  auto s = make_reduction_strategy(strategy);
  ReductionOptions options;
  options.tolerance = tolerance;
  ReductionResult result;
  {
    py::gil_scoped_release release;
    result = reduce_rule_base(problem, base, *s, options);
  }
  auto log = table<7>(result.evaluations, [](const ReductionEvaluation& e) {
    return std::array<double, 7>{
        double(e.evaluation), double(e.rules), double(e.steps),       e.reward,
        double(e.removed),    e.removed_q,     e.accepted ? 1.0 : 0.0};
  });
  py::dict d;
  d["rules"] = rules_array(result.rules);
  d["columns"] = columns(problem);
  d["evaluations"] = std::move(log);
  d["evaluation_columns"] = std::vector<std::string>{"evaluation", "rules",     "steps",   "reward",
                                                     "removed",    "removed_q", "accepted"};
  d["reward"] = result.reward;
  d["steps"] = result.steps;
  return d;
}

py::dict evaluate(const std::string& env, const Array& rules, std::size_t episodes,
                  std::uint64_t seed) {
  const Problem problem = make_problem(env);
  const RuleBase base = rule_base_of(rules, problem);
  if (episodes == 0) throw Error(ErrorCategory::kValidation, "episodes must be at least 1");
  EvaluationSummary e;
  {
    py::gil_scoped_release release;
    e = evaluate_episodes(problem, base, episodes, seed);
  }
  std::vector<double> returns, steps;
  for (const auto& r : e.episodes) {
    returns.push_back(r.reward);
    steps.push_back(double(r.steps));
  }
  py::dict d;
  d["returns"] = vector_array(returns);
  d["steps"] = vector_array(steps);
  d["mean_return"] = e.mean_return;
  d["std_return"] = e.std_return;
  d["min_return"] = e.min_return;
  d["max_return"] = e.max_return;
  return d;
}

}  // namespace

void bind_friq(py::module_& m) {
  py::class_<Env>(m, "Env", "A registered environment with its time limit (step by step)")
      .def(py::init<const std::string&>(), py::arg("id"))
      .def("reset", &Env::reset, py::arg("seed") = py::none(), "-> (observation, info)")
      .def("step", &Env::step, py::arg("action"),
           "-> (observation, reward, terminated, truncated, info)")
      .def_property_readonly("action_n", &Env::action_n)
      .def_property_readonly("action_start", &Env::action_start)
      .def_property_readonly("observation_low", &Env::low)
      .def_property_readonly("observation_high", &Env::high)
      .def_property_readonly("id", &Env::id)
      .def_property_readonly("max_episode_steps", &Env::max_episode_steps)
      .def_property_readonly("reward_threshold", &Env::reward_threshold);
  m.def("envs", [] {
    std::vector<py::dict> out;
    for (const EnvSpec& s : registered_envs()) {
      py::dict d;
      d["id"] = std::string(s.id);
      d["title"] = std::string(s.title);
      d["max_episode_steps"] = s.max_episode_steps;
      d["reward_threshold"] = s.reward_threshold;
      out.push_back(std::move(d));
    }
    return out;
  });
  m.def("hyperparameter_names", &hyperparameter_names);
  m.def("train", &train, py::arg("env"), py::arg("episodes") = py::none(), py::arg("stop") = true,
        py::arg("hyperparameters") = std::map<std::string, std::string>{});
  m.def("reduce", &reduce, py::arg("env"), py::arg("rules"), py::arg("strategy") = "min-q",
        py::arg("tolerance") = 0.0);
  m.def("evaluate", &evaluate, py::arg("env"), py::arg("rules"), py::arg("episodes") = 1,
        py::arg("seed") = 0);
  m.def(
      "load_rule_base",
      [](const std::string& path, const std::string& env) {
        const Problem problem = make_problem(env);
        return rules_array(load_rule_base(path, problem));
      },
      py::arg("path"), py::arg("env"));
}

}  // namespace ethoarena::python
