// the compiled half of the swarmnav Python package (swarmnav._core): the env types and the
// experiment runner over NumPy arrays; the Python half (swarmnav/*.py) wraps them in the
// Gymnasium and PettingZoo conventions
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <exception>
#include <memory>
#include <thread>

#include "core/numerical_error.hpp"
#include "core/stop.hpp"
#include "experiment/experiment.hpp"
#include "io/input_error.hpp"
#include "io/results.hpp"
#include "io/run_inputs.hpp"
#include "io/spec_json.hpp"
#include "io/world_json.hpp"
#include "python/cell_env.hpp"
#include "python/vector_env.hpp"

namespace py = pybind11;
using namespace swarmnav;
using namespace swarmnav::python;

namespace {

template <class T>
std::span<T> span_of(py::array_t<T>& a) {
  return {a.mutable_data(), static_cast<std::size_t>(a.size())};
}
std::span<std::uint8_t> bytes_of(py::array_t<bool>& a) {
  return {reinterpret_cast<std::uint8_t*>(a.mutable_data()), static_cast<std::size_t>(a.size())};
}

// the vector env with the model it steps on
struct PyVectorEnv {
  PyVectorEnv(const std::string& world_file, int num_envs, int max_steps, std::uint64_t seed)
      : in(read_env_inputs({world_file, 1, "grid", max_steps, {}})),
        model(GridModel::build(in.world)),
        env(model, num_envs, max_steps, seed) {}
  EnvInputs in;
  GridModel model;
  VectorGridEnv env;
};

// the curves of one algorithm as an attempts x 4 array: mean, std, min, max
py::array_t<double> curve_array(const std::vector<CurvePoint>& curve) {
  py::array_t<double> a({static_cast<py::ssize_t>(curve.size()), py::ssize_t{4}});
  auto m = a.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < static_cast<py::ssize_t>(curve.size()); ++i) {
    const CurvePoint& p = curve[i];
    m(i, 0) = p.mean;
    m(i, 1) = p.std;
    m(i, 2) = p.min;
    m(i, 3) = p.max;
  }
  return a;
}

// one experiment as `swarmnav run` makes it: summary.json's text and the curves. It runs on
// its own thread while this one, every 50 ms, lets Python see a Ctrl-C: then the runs are
// stopped between attempts and KeyboardInterrupt is raised
py::tuple run_experiment_py(const std::string& world_file, const std::vector<std::string>& settings, int threads) {
  const LoadedWorld in = load_world_or_default(world_file);
  ParamSet set;
  for (const std::string& s : settings) set.apply_setting(s, "run");
  set.check();
  const RunInputs files = load_run_inputs(set.params.plan, in.world, in.source);
  check_experiment(in.world, in.source, set.params, files, threads, {});
  StopFlag stop{false};
  ResultsDoc doc;
  std::exception_ptr failure;
  std::atomic<bool> done{false};
  std::thread worker([&] {
    try {
      doc = run_experiment(in.world, in.source, set.params, files, threads, RecordOptions{0, &stop});
    } catch (...) {
      failure = std::current_exception();
    }
    done = true;
  });
  bool interrupted = false;
  while (!done) {
    {
      const py::gil_scoped_release unlocked;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    if (!interrupted && PyErr_CheckSignals() != 0) {
      interrupted = true;
      stop = true;
    }
  }
  worker.join();
  if (interrupted) throw py::error_already_set();  // the KeyboardInterrupt PyErr_CheckSignals set
  if (failure) std::rethrow_exception(failure);
  py::dict curves, agent_curves;
  for (const AlgorithmResult& a : doc.algorithms) {
    curves[py::str(a.summary.name)] = curve_array(a.curve);
    py::list per_agent;
    for (const auto& c : a.agent_curves) per_agent.append(curve_array(c));
    agent_curves[py::str(a.summary.name)] = per_agent;
  }
  return py::make_tuple(summary_json(doc), curves, agent_curves);
}

// bad input ⇒ ValueError (the caller's error), a NaN in a table ⇒ RuntimeError (the run's)
void bind_errors(py::module_& m) {
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<NumericalError>(m, "NumericalError", PyExc_RuntimeError);
}

// CellEnv ⇒ its constructor, reset and step (the GIL released while it steps)
void bind_cell_env_stepping(py::class_<CellEnv>& cell_env) {
  cell_env
      .def(py::init([](const std::string& world, int agents, const std::string& env, int max_steps,
                       const std::vector<std::string>& settings) {
             return std::make_unique<CellEnv>(CellEnvDef{world, agents, env, max_steps, settings});
           }),
           py::arg("world"), py::arg("agents"), py::arg("env"), py::arg("max_steps"), py::arg("settings"))
      .def(
          "reset",
          [](CellEnv& e, std::optional<std::uint64_t> seed) {
            const py::gil_scoped_release unlocked;
            e.reset(seed);
          },
          py::arg("seed") = py::none())
      .def("step", [](CellEnv& e, const std::vector<int>& actions) {
        const py::gil_scoped_release unlocked;  // a physical step runs Bullet for a while
        e.step(actions);
      });
}

// CellEnv ⇒ what it shows: its cells, observations, outcomes, state, and a rendered image
void bind_cell_env_readouts(py::class_<CellEnv>& cell_env) {
  cell_env.def("cell", &CellEnv::cell)
      .def("observation", &CellEnv::observation)
      .def_property_readonly("states", &CellEnv::states)
      .def("searching", &CellEnv::searching)
      .def("reward", [](const CellEnv& e, int i) { return e.outcome(i).reward; })
      .def("arrived", [](const CellEnv& e, int i) { return e.outcome(i).arrived; })
      .def("collided", &CellEnv::collided)
      .def_property_readonly("agents", &CellEnv::agents)
      .def_property_readonly("side", &CellEnv::side)
      .def_property_readonly("steps", &CellEnv::steps)
      .def_property_readonly("goal", &CellEnv::goal)
      .def_property_readonly("done", &CellEnv::done)
      .def_property_readonly("truncated", &CellEnv::truncated)
      .def_property_readonly("max_steps", &CellEnv::max_steps)
      .def_property_readonly("physical", &CellEnv::physical)
      .def_property_readonly("world_name", [](const CellEnv& e) { return e.world().name; })
      .def(
          "render",
          [](CellEnv& e, int size) {
            const render::Image img = e.render(size);
            py::array_t<std::uint8_t> a({img.height, img.width, 3});
            std::copy(img.rgb.begin(), img.rgb.end(), a.mutable_data());
            return a;
          },
          py::arg("size") = 512);
}

// the module ⇒ CellEnv, the cell-world env of one world on the grid or the robots
void bind_cell_env(py::module_& m) {
  py::class_<CellEnv> cell_env(m, "CellEnv");
  bind_cell_env_stepping(cell_env);
  bind_cell_env_readouts(cell_env);
}

// the module ⇒ VectorEnv, num_envs grid envs stepped at once over NumPy arrays
void bind_vector_env(py::module_& m) {
  py::class_<PyVectorEnv>(m, "VectorEnv")
      .def(py::init<const std::string&, int, int, std::uint64_t>(), py::arg("world"), py::arg("num_envs"),
           py::arg("max_steps"), py::arg("seed"))
      .def(
          "reset",
          [](PyVectorEnv& v, std::optional<std::uint64_t> seed) {
            py::array_t<std::int32_t> cells(v.env.size());
            v.env.reset(seed, span_of(cells));
            return cells;
          },
          py::arg("seed") = py::none())
      .def("step",
           [](PyVectorEnv& v, py::array_t<std::int64_t, py::array::c_style | py::array::forcecast> actions) {
             const py::ssize_t k = v.env.size();
             py::array_t<std::int32_t> cell(k), final_cell(k);
             py::array_t<double> reward(k);
             py::array_t<bool> terminated(k), truncated(k);
             const VectorStep out{span_of(cell), span_of(reward), bytes_of(terminated), bytes_of(truncated),
                                  span_of(final_cell)};
             const std::span<const std::int64_t> in(actions.data(), static_cast<std::size_t>(actions.size()));
             {
               const py::gil_scoped_release unlocked;
               v.env.step(in, out);
             }
             return py::make_tuple(cell, reward, terminated, truncated, final_cell);
           })
      .def_property_readonly("num_envs", [](const PyVectorEnv& v) { return v.env.size(); })
      .def_property_readonly("max_steps", [](const PyVectorEnv& v) { return v.env.max_steps(); })
      .def_property_readonly("side", [](const PyVectorEnv& v) { return v.model.grid.n; });
}

// the module ⇒ run, one experiment as `swarmnav run` makes it
void bind_runs(py::module_& m) {
  m.def("run", &run_experiment_py, py::arg("world"), py::arg("settings"), py::arg("threads"),
        "one experiment as `swarmnav run` makes it: (summary.json text, curves, agent curves)");
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "swarmnav's C++ core: cell-world envs, the vector env, the experiment runner";
  bind_errors(m);
  bind_cell_env(m);
  bind_vector_env(m);
  bind_runs(m);
}
