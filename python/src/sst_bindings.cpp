// ethoarena._core.sst: the in-process Strange Situation Test; the report is report.json's text,
// turned into a dict by python/ethoarena/sst.py.
#include <pybind11/stl.h>

#include <string>

#include "bindings.hpp"
#include "ethoarena/sst/in_process_run.hpp"
#include "ethoarena/sst/report.hpp"
#include "ethoarena/sst/scene_inputs.hpp"

namespace py = pybind11;

namespace ethoarena::python {

void bind_sst(py::module_& m) {
  m.def(
      "run_report_json",
      [](std::uint64_t seed, const std::string& scenario, const std::string& profile,
         const std::string& model) {
        sst::SceneInputs in;
        in.seed = seed;
        in.scenario = scenario;
        in.profile = profile;
        in.model = model;
        sst::RunOptions options = sst::run_options(in);
        std::string json;
        {
          py::gil_scoped_release release;
          sst::InProcessRun runner(std::move(options));
          json = sst::report_json(runner.run());
        }
        return json;
      },
      py::arg("seed") = 1, py::arg("scenario") = "", py::arg("profile") = "", py::arg("model") = "",
      "Runs the SST in process (empty paths: the defaults) and returns report.json's text");
}

}  // namespace ethoarena::python
