/// Scenarios, episodes and batches from Python: load_scenario, run (optionally with a Python
/// controller as the local planner, and a video), batch (the worker pool, GIL released).

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <vector>

#include "control/rolling_window.hpp"
#include "episode/batch.hpp"
#include "episode/episode_io.hpp"
#include "episode/episode_runner.hpp"
#include "episode/step_env.hpp"
#include "python/common.hpp"
#include "scenario/scenario_io.hpp"

namespace navbed::python {
namespace {

using Loaded = std::shared_ptr<const scenario::LoadedScenario>;

Loaded LoadScenario(const std::string& path, const std::vector<std::string>& overrides) {
  std::vector<scenario::Override> parsed;
  for (const std::string& o : overrides) parsed.push_back(scenario::Override{o});
  return Guarded("ScenarioError", [&] {
    return std::make_shared<const scenario::LoadedScenario>(scenario::LoadScenario(path, parsed));
  });
}

/// The window's clearance, callable from Python during one compute() only.
struct ClearanceProbe {
  const control::RollingWindow* window = nullptr;
  double operator()(double x, double y) const {
    if (!window) throw std::runtime_error("state['clearance'] is valid only inside compute()");
    return window->Clearance(Vec2(x, y));
  }
};

py::array_t<double> Vector(std::initializer_list<double> values) {
  py::array_t<double> a(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

/// A Python object with compute(state) -> (v, w) as navbed's local planner. The state: t,
/// pose (x, y, yaw), twist (v, w), goal and guide_point (world, m), path (k x 2, the global path
/// ahead), obstacles (k x 4: x, y, radius, and 0), clearance (a function of x, y: the rolling
/// window's), and observation (navbed.Env's default observation: scan, goal, twist).
class PythonPlanner : public control::LocalPlanner {
 public:
  PythonPlanner(py::object controller, std::shared_ptr<const episode::Episode*> episode,
                double reach_m)
      : controller_(std::move(controller)), episode_(std::move(episode)), reach_m_(reach_m) {}
  std::string_view name() const override { return "python"; }
  double clearance_reach_m() const override { return reach_m_; }

  control::LocalPlan Compute(const control::LocalPlanInput& in) override {
    py::gil_scoped_acquire gil;
    py::dict state;
    state["t"] = in.t_s;
    state["pose"] = Vector({in.pose.p_m.x(), in.pose.p_m.y(), in.pose.yaw_rad});
    state["twist"] = Vector({in.twist.v_mps, in.twist.w_radps});
    state["goal"] = Vector({in.goal_m.x(), in.goal_m.y()});
    state["guide_point"] = Vector({in.guide_point_m.x(), in.guide_point_m.y()});
    py::array_t<double> path({static_cast<py::ssize_t>(in.path_m.size()), py::ssize_t{2}});
    for (std::size_t k = 0; k < in.path_m.size(); ++k) {
      path.mutable_at(k, 0) = in.path_m[k].x();
      path.mutable_at(k, 1) = in.path_m[k].y();
    }
    state["path"] = path;
    py::array_t<double> obstacles({static_cast<py::ssize_t>(in.obstacles.size()), py::ssize_t{4}});
    for (std::size_t k = 0; k < in.obstacles.size(); ++k) {
      const TrackedObstacle& o = in.obstacles[k];
      obstacles.mutable_at(k, 0) = o.p_m.x();
      obstacles.mutable_at(k, 1) = o.p_m.y();
      obstacles.mutable_at(k, 2) = o.radius_m;
      obstacles.mutable_at(k, 3) = 0.0;
    }
    state["obstacles"] = obstacles;
    auto probe = std::make_shared<ClearanceProbe>(ClearanceProbe{in.window});
    state["clearance"] = py::cpp_function([probe](double x, double y) { return (*probe)(x, y); });
    if (*episode_) state["observation"] = Observation(**episode_);
    const py::object result = controller_.attr("compute")(state);
    probe->window = nullptr;
    const auto vw = result.cast<std::pair<double, double>>();
    control::LocalPlan plan;
    plan.command = Twist2{vw.first, vw.second};
    plan.can_translate = true;
    return plan;
  }

  static py::dict Observation(const episode::Episode& e) {
    const int beams = e.scenario().scenario.lidar.beams;
    py::array_t<float> scan(beams), goal(2), twist(2);
    episode::ObserveEpisode(e, 0, scan.mutable_data(), goal.mutable_data(), twist.mutable_data(),
                            nullptr);
    py::dict obs;
    obs["scan"] = scan;
    obs["goal"] = goal;
    obs["twist"] = twist;
    return obs;
  }

 private:
  py::object controller_;
  std::shared_ptr<const episode::Episode*> episode_;
  double reach_m_;
};

py::dict TraceArrays(const episode::EpisodeResult& r) {
  py::dict out;
  std::vector<py::array_t<double>> columns;
  for (std::size_t c = 0; c < episode::kTraceColumns.size(); ++c) {
    columns.emplace_back(static_cast<py::ssize_t>(r.trace.size()));
  }
  for (std::size_t k = 0; k < r.trace.size(); ++k) {
    const auto values = episode::TraceValues(r.trace[k]);
    for (std::size_t c = 0; c < values.size(); ++c) columns[c].mutable_at(k) = values[c];
  }
  for (std::size_t c = 0; c < columns.size(); ++c) {
    out[py::str(std::string(episode::kTraceColumns[c]))] = columns[c];
  }
  return out;
}

/// (the result's JSON text, the trace's columns or None).
py::tuple Run(const Loaded& loaded, std::uint64_t seed, bool trace, py::object controller,
              const std::string& video) {
  episode::EpisodeOptions options;
  auto episode_ref = std::make_shared<const episode::Episode*>(nullptr);
  if (!controller.is_none()) {
    if (!py::hasattr(controller, "compute")) {
      throw py::type_error("controller must have a method compute(state) -> (v, w)");
    }
    options.local_planner = [controller, episode_ref](const control::LocalPlannerSettings& s) {
      return std::make_unique<PythonPlanner>(controller, episode_ref, s.clearance_horizon_m);
    };
  }
  episode::EpisodeResult result;
  Guarded("InputError", [&] {
    if (!video.empty()) {
      result = episode::WriteEpisodeVideo(*loaded, seed, video, std::move(options));
      return;
    }
    const bool python = !controller.is_none();
    std::optional<py::gil_scoped_release> release;
    if (!python) release.emplace();
    episode::Episode e(*loaded, seed, std::move(options));
    *episode_ref = &e;
    while (e.Advance()) {
    }
    result = e.TakeResult();
    *episode_ref = nullptr;
  });
  return py::make_tuple(episode::EpisodeJson(result, -1),
                        trace ? py::object(TraceArrays(result)) : py::object(py::none()));
}

py::dict Batch(const episode::BatchOptions& options) {
  const episode::BatchProgress p = Guarded("ScenarioError", [&] {
    py::gil_scoped_release release;
    return episode::RunBatch(options);
  });
  py::dict out;
  out["done"] = p.done;
  out["total"] = p.total;
  out["failed"] = p.failed;
  out["skipped"] = p.skipped;
  out["elapsed_s"] = p.elapsed_s;
  return out;
}

}  // namespace

void BindScenario(py::module_& m) {
  py::class_<scenario::LoadedScenario, std::shared_ptr<scenario::LoadedScenario>>(
      m, "Scenario", "A loaded, validated scenario (navbed.load_scenario makes one).")
      .def_property_readonly("name", [](const scenario::LoadedScenario& l) { return l.scenario.name; })
      .def_property_readonly("seed", [](const scenario::LoadedScenario& l) { return l.scenario.seed; })
      .def_property_readonly("control_hz", [](const scenario::LoadedScenario& l) { return l.scenario.sim.control_hz; })
      .def_property_readonly("physics_hz", [](const scenario::LoadedScenario& l) { return l.scenario.sim.physics_hz; })
      .def_property_readonly("time_limit_s", [](const scenario::LoadedScenario& l) { return l.scenario.sim.time_limit_s; })
      .def_property_readonly("beams", [](const scenario::LoadedScenario& l) { return l.scenario.lidar.beams; })
      .def_property_readonly("range_m", [](const scenario::LoadedScenario& l) { return l.scenario.lidar.range_m; })
      .def_property_readonly("robot_radius_m", [](const scenario::LoadedScenario& l) { return l.scenario.robot.radius_m; });
  m.def("load_scenario", &LoadScenario, py::arg("path"), py::arg("overrides"),
        "Reads and validates a scenario file with key.path=value overrides.");
  m.def("run", &Run, py::arg("scenario"), py::arg("seed"), py::arg("trace"), py::arg("controller"),
        py::arg("video"), "One episode: (JSON text, trace columns or None).");
  py::class_<episode::BatchOptions>(m, "BatchOptions")
      .def(py::init<>())
      .def_readwrite("scenarios", &episode::BatchOptions::scenarios)
      .def_readwrite("first_seed", &episode::BatchOptions::first_seed)
      .def_readwrite("last_seed", &episode::BatchOptions::last_seed)
      .def_readwrite("jobs", &episode::BatchOptions::jobs)
      .def_readwrite("vary", &episode::BatchOptions::vary)
      .def_readwrite("variants", &episode::BatchOptions::variants)
      .def_readwrite("overrides", &episode::BatchOptions::overrides)
      .def_readwrite("out", &episode::BatchOptions::out);
  m.def("batch", &Batch, py::arg("options"), "navbed batch: counts; the records are in options.out.");
}

}  // namespace navbed::python
