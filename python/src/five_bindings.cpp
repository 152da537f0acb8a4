// ethoarena._core.five: FLL rule bases and their FIVE conclusions over numpy arrays.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "bindings.hpp"
#include "ethoarena/common/error.hpp"
#include "ethoarena/five/linguistic.hpp"

namespace py = pybind11;

namespace ethoarena::python {

namespace {

// An FLL rule base compiled once per output.
class FllRuleBase {
 public:
  explicit FllRuleBase(const std::string& path) : rb_(five::load_fll(path)) {
    for (std::size_t o = 0; o < rb_.outputs.size(); ++o)
      reasoners_.push_back(rb_.compile(o));
  }

  [[nodiscard]] std::vector<std::string> inputs() const {
    std::vector<std::string> n;
    for (const auto& v : rb_.inputs)
      n.push_back(v.name);
    return n;
  }
  [[nodiscard]] std::vector<std::string> outputs() const {
    std::vector<std::string> n;
    for (const auto& v : rb_.outputs)
      n.push_back(v.name);
    return n;
  }
  [[nodiscard]] std::vector<std::string> warnings() const {
    std::vector<std::string> w;
    for (const auto& g : rb_.ignored_settings)
      w.push_back(g.where.str() + ": " + g.key + " " + g.value);
    return w;
  }

  // x: shape (d,) -> float, or (n, d) -> array (n,). NaN = don't care.
  [[nodiscard]] py::object conclude(
      const py::array_t<double, py::array::c_style | py::array::forcecast>& x,
      const std::string& output) const {
    const five::Reasoner& r = reasoner(output);
    const std::size_t d = rb_.inputs.size();
    if (x.ndim() == 1) {
      check_width(static_cast<std::size_t>(x.shape(0)), d);
      return py::float_(r.conclude(std::span<const double>(x.data(), d)));
    }
    if (x.ndim() != 2) {
      throw Error(ErrorCategory::kValidation, "observations must be a 1-D or 2-D array");
    }
    check_width(static_cast<std::size_t>(x.shape(1)), d);
    const auto n = static_cast<std::size_t>(x.shape(0));
    py::array_t<double> y(static_cast<py::ssize_t>(n));
    auto out = y.mutable_unchecked<1>();
    for (std::size_t i = 0; i < n; ++i)
      out(static_cast<py::ssize_t>(i)) = r.conclude(std::span<const double>(x.data() + i * d, d));
    return std::move(y);
  }

  [[nodiscard]] py::array_t<double> weights(
      const py::array_t<double, py::array::c_style | py::array::forcecast>& x,
      const std::string& output) const {
    const five::Reasoner& r = reasoner(output);
    if (x.ndim() != 1) throw Error(ErrorCategory::kValidation, "weights need one observation");
    check_width(static_cast<std::size_t>(x.shape(0)), rb_.inputs.size());
    const auto w = r.weights(std::span<const double>(x.data(), rb_.inputs.size()));
    return py::array_t<double>(static_cast<py::ssize_t>(w.size()), w.data());
  }

 private:
  const five::Reasoner& reasoner(const std::string& output) const {
    if (output.empty()) {
      if (reasoners_.empty()) throw Error(ErrorCategory::kValidation, "no output variables");
      return reasoners_.front();
    }
    const auto o = rb_.output_index(output);
    if (!o) throw Error(ErrorCategory::kValidation, "no output variable '" + output + "'");
    return reasoners_[*o];
  }
  static void check_width(std::size_t got, std::size_t want) {
    if (got != want) {
      throw Error(ErrorCategory::kValidation, "observations have " + std::to_string(got) +
                                                  " values, the rule base has " +
                                                  std::to_string(want) + " inputs");
    }
  }

  five::LinguisticRuleBase rb_;
  std::vector<five::Reasoner> reasoners_;
};

}  // namespace

void bind_five(py::module_& m) {
  py::class_<FllRuleBase>(m, "FllRuleBase", "An FLL rule base compiled for FIVE")
      .def(py::init<const std::string&>(), py::arg("path"))
      .def_property_readonly("inputs", &FllRuleBase::inputs, "input variable names, in order")
      .def_property_readonly("outputs", &FllRuleBase::outputs, "output variable names")
      .def_property_readonly("warnings", &FllRuleBase::warnings,
                             "fuzzylite settings FIVE does not use (file:line: key value)")
      .def("conclude", &FllRuleBase::conclude, py::arg("x"), py::arg("output") = "",
           "FIVE conclusion: x of shape (d,) gives a float, (n, d) an array of n; NaN = don't "
           "care; output: a name (default: the first output)")
      .def("weights", &FllRuleBase::weights, py::arg("x"), py::arg("output") = "",
           "normalised rule weights for one observation");
}

}  // namespace ethoarena::python
