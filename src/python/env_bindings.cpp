/// navbed.Env's and navbed.VectorEnv's compiled halves: episode::StepEnv and VectorStepEnv
/// with numpy arrays in and out (fresh arrays each step: a caller may keep them), the GIL
/// released while the worlds step, and the top-view rendering as an RGB image.

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "episode/episode_io.hpp"
#include "episode/step_env.hpp"
#include "python/common.hpp"
#include "render/renderer.hpp"

namespace navbed::python {
namespace {

using Loaded = std::shared_ptr<const scenario::LoadedScenario>;
using episode::StepEnv;
using episode::VectorStepEnv;

episode::StepEnvConfig ConfigOf(const std::string& action, int window_cells, int max_tracks) {
  episode::StepEnvConfig config;
  if (action == "twist") {
    config.action = episode::ActionKind::kTwist;
  } else if (action == "wheels") {
    config.action = episode::ActionKind::kWheels;
  } else {
    throw py::value_error("action must be 'twist' or 'wheels', not '" + action + "'");
  }
  if (window_cells < 0) throw py::value_error("window_cells must be >= 0");
  config.window_cells = window_cells;
  if (max_tracks < 0) throw py::value_error("max_tracks must be >= 0");
  config.max_tracks = max_tracks;
  return config;
}

/// One observation's arrays, rows of n (n = 0: no leading dimension).
struct Arrays {
  py::array_t<float> scan, goal, twist;
  py::object window = py::none();
  py::object tracks = py::none();
  py::array_t<double> distance;  ///< rows of n (none for one env: its distance is a float)

  Arrays(int n, int beams, int cells, int max_tracks)
      : scan(n ? std::vector<py::ssize_t>{n, beams} : std::vector<py::ssize_t>{beams}),
        goal(n ? std::vector<py::ssize_t>{n, 2} : std::vector<py::ssize_t>{2}),
        twist(n ? std::vector<py::ssize_t>{n, 2} : std::vector<py::ssize_t>{2}),
        distance(n) {
    if (cells > 0) {
      window = py::array_t<std::uint8_t>(n ? std::vector<py::ssize_t>{n, cells, cells}
                                           : std::vector<py::ssize_t>{cells, cells});
    }
    if (max_tracks > 0) {
      const py::ssize_t fields = episode::kTrackFields;
      tracks = py::array_t<float>(n ? std::vector<py::ssize_t>{n, max_tracks, fields}
                                    : std::vector<py::ssize_t>{max_tracks, fields});
    }
  }
  std::uint8_t* window_data() {
    return window.is_none() ? nullptr : window.cast<py::array_t<std::uint8_t>>().mutable_data();
  }
  float* tracks_data() {
    return tracks.is_none() ? nullptr : tracks.cast<py::array_t<float>>().mutable_data();
  }
  py::tuple Tuple() const { return py::make_tuple(scan, goal, twist, window, tracks); }
};

Arrays ObserveOne(const StepEnv& env) {
  Arrays a(0, env.beams(), env.config().window_cells, env.config().max_tracks);
  env.Observe(a.scan.mutable_data(), a.goal.mutable_data(), a.twist.mutable_data(), a.window_data(),
              a.tracks_data());
  return a;
}

/// A StepEnv with a lazily made renderer.
struct PyEnv {
  PyEnv(Loaded loaded, const std::string& action, int window_cells, int max_tracks)
      : env(std::move(loaded), ConfigOf(action, window_cells, max_tracks)) {}
  StepEnv env;
  std::unique_ptr<render::Renderer> renderer;
};

void RequireRunning(const StepEnv& env) {
  if (!env.running()) throw py::value_error("the episode has ended: call reset() first");
}

py::array_t<std::uint8_t> Render(PyEnv& e, int width, int height) {
  if (!e.renderer || e.renderer->width() != width || e.renderer->height() != height) {
    e.renderer = Guarded("InputError", [&] { return std::make_unique<render::Renderer>(width, height); });
  }
  const std::vector<std::uint8_t>& rgba =
      e.renderer->Draw(render::BuildScene(e.env.episode().SceneNow()), render::ViewMode::kTop);
  py::array_t<std::uint8_t> rgb({height, width, 3});
  std::uint8_t* out = rgb.mutable_data();
  for (std::size_t p = 0; p < static_cast<std::size_t>(width) * height; ++p) {
    for (int c = 0; c < 3; ++c) out[3 * p + c] = rgba[4 * p + c];
  }
  return rgb;
}

void BindStepEnv(py::module_& m) {
  py::class_<PyEnv>(m, "StepEnv", "One episode stepped a control period at a time.")
      .def(py::init<Loaded, const std::string&, int, int>(), py::arg("scenario"), py::arg("action"),
           py::arg("window_cells"), py::arg("max_tracks") = 0)
      .def("reset",
           [](PyEnv& e, std::uint64_t seed) {
             py::gil_scoped_release release;
             e.env.Reset(seed);
           })
      .def(
          "step",
          [](PyEnv& e, double a0, double a1) {
            RequireRunning(e.env);
            const episode::StepStatus s = Guarded("InputError", [&] {
              py::gil_scoped_release release;
              return e.env.Step(a0, a1);
            });
            Arrays a = ObserveOne(e.env);
            return py::make_tuple(a.Tuple(), e.env.distance_to_goal_m(), s.terminated, s.truncated,
                                  e.env.episode().time_s());
          },
          "Steps; returns ((scan, goal, twist, window, tracks), distance to goal, terminated, "
          "truncated, time_s).")
      .def("observe",
           [](const PyEnv& e) {
             Arrays a = ObserveOne(e.env);
             return py::make_tuple(a.Tuple(), e.env.distance_to_goal_m());
           })
      .def("expert_action",
           [](PyEnv& e) {
             RequireRunning(e.env);
             const auto a = e.env.ExpertAction();
             return py::make_tuple(a[0], a[1]);
           })
      .def("result_json",
           [](PyEnv& e) { return episode::EpisodeJson(e.env.episode().Finish(), -1); })
      .def("render", &Render, py::arg("width"), py::arg("height"))
      .def_property_readonly("running", [](const PyEnv& e) { return e.env.running(); })
      .def_property_readonly("time_s", [](const PyEnv& e) { return e.env.episode().time_s(); })
      .def_property_readonly("outcome",
                             [](PyEnv& e) {
                               return e.env.running()
                                          ? std::string()
                                          : std::string(ToString(e.env.episode().Finish().outcome));
                             })
      .def_property_readonly("seed", [](const PyEnv& e) { return e.env.seed(); })
      .def_property_readonly("action_low", [](const PyEnv& e) { return e.env.action_low(); })
      .def_property_readonly("action_high", [](const PyEnv& e) { return e.env.action_high(); })
      .def_property_readonly("beams", [](const PyEnv& e) { return e.env.beams(); })
      .def_property_readonly("range_m", [](const PyEnv& e) { return e.env.max_range_m(); });
}

/// A VectorStepEnv with the bookkeeping navbed.VectorEnv needs each step done here: each env's
/// seed (the next episode takes the previous seed + n), its distance to the goal before the
/// step (for the progress), and the final observations of ended episodes (kept in C++
/// buffers, turned into arrays only for the envs that ended).
struct PyVectorEnv {
  PyVectorEnv(Loaded loaded, const std::string& action, int window_cells, int n, int threads,
              int track_rows)
      : env(std::move(loaded), ConfigOf(action, window_cells, track_rows), n, threads),
        beams(env.env(0).beams()),
        cells(window_cells),
        max_tracks(track_rows),
        seeds(n),
        distance(n),
        final_scan(static_cast<std::size_t>(n) * beams),
        final_goal(2 * n),
        final_twist(2 * n),
        final_window(static_cast<std::size_t>(n) * cells * cells),
        final_tracks(static_cast<std::size_t>(n) * max_tracks * episode::kTrackFields),
        final_distance(n) {}
  VectorStepEnv env;
  int beams, cells, max_tracks;
  std::vector<std::uint64_t> seeds;  ///< each env's current episode's seed
  std::vector<double> distance;      ///< each env's distance to the goal after the last step
  std::vector<float> final_scan, final_goal, final_twist;
  std::vector<std::uint8_t> final_window;
  std::vector<float> final_tracks;
  std::vector<double> final_distance;
};

VectorStepEnv::Output OutputOf(Arrays& now, PyVectorEnv& v) {
  VectorStepEnv::Output out;
  out.scan = now.scan.mutable_data();
  out.goal = now.goal.mutable_data();
  out.twist = now.twist.mutable_data();
  out.window = now.window_data();
  out.tracks = now.tracks_data();
  out.distance_m = now.distance.mutable_data();
  out.final_scan = v.final_scan.data();
  out.final_goal = v.final_goal.data();
  out.final_twist = v.final_twist.data();
  out.final_window = v.cells > 0 ? v.final_window.data() : nullptr;
  out.final_tracks = v.max_tracks > 0 ? v.final_tracks.data() : nullptr;
  out.final_distance_m = v.final_distance.data();
  return out;
}

/// Row k of the final-observation buffers as (scan, goal, twist, window or None, tracks or
/// None).
py::tuple FinalObservation(const PyVectorEnv& v, int k) {
  py::array_t<float> scan(v.beams), goal(2), twist(2);
  std::copy_n(v.final_scan.data() + static_cast<std::size_t>(k) * v.beams, v.beams,
              scan.mutable_data());
  std::copy_n(v.final_goal.data() + 2 * k, 2, goal.mutable_data());
  std::copy_n(v.final_twist.data() + 2 * k, 2, twist.mutable_data());
  py::object window = py::none();
  if (v.cells > 0) {
    py::array_t<std::uint8_t> w({v.cells, v.cells});
    std::copy_n(v.final_window.data() + static_cast<std::size_t>(k) * v.cells * v.cells,
                v.cells * v.cells, w.mutable_data());
    window = w;
  }
  py::object tracks = py::none();
  if (v.max_tracks > 0) {
    const std::size_t floats = static_cast<std::size_t>(v.max_tracks) * episode::kTrackFields;
    py::array_t<float> t(
        {static_cast<py::ssize_t>(v.max_tracks), static_cast<py::ssize_t>(episode::kTrackFields)});
    std::copy_n(v.final_tracks.data() + k * floats, floats, t.mutable_data());
    tracks = t;
  }
  return py::make_tuple(scan, goal, twist, window, tracks);
}

py::array_t<std::uint64_t> SeedArray(const std::vector<std::uint64_t>& seeds) {
  py::array_t<std::uint64_t> a(static_cast<py::ssize_t>(seeds.size()));
  std::copy(seeds.begin(), seeds.end(), a.mutable_data());
  return a;
}

/// (observation, distance, progress, seeds, terminated, truncated, ended): progress is the
/// step's decrease of each env's distance to the goal (to the final one for an env that
/// ended), seeds the seed each env ran in this step, ended a list of (k, final observation,
/// final distance, result JSON) for the envs whose episode ended.
py::tuple VectorStep(
    PyVectorEnv& v, const py::array_t<double, py::array::c_style | py::array::forcecast>& actions) {
  const int n = v.env.size();
  if (actions.ndim() != 2 || actions.shape(0) != n || actions.shape(1) != 2)
    throw py::value_error("actions must have shape (" + std::to_string(n) + ", 2)");
  std::vector<std::uint64_t> next(n);
  for (int k = 0; k < n; ++k) next[k] = v.seeds[k] + static_cast<std::uint64_t>(n);
  Arrays now(n, v.beams, v.cells, v.max_tracks);
  const VectorStepEnv::Output out = OutputOf(now, v);
  std::vector<episode::StepStatus> status;
  Guarded("InputError", [&] {
    py::gil_scoped_release release;
    v.env.Step(actions.data(), next, status, out);
  });
  py::array_t<bool> terminated(n), truncated(n);
  py::array_t<double> progress(n);
  const py::array_t<std::uint64_t> ran = SeedArray(v.seeds);
  py::list ended;
  const double* distance = now.distance.data();
  for (int k = 0; k < n; ++k) {
    terminated.mutable_at(k) = status[k].terminated;
    truncated.mutable_at(k) = status[k].truncated;
    const episode::EpisodeResult* r = v.env.last_result(k);
    progress.mutable_at(k) = v.distance[k] - (r ? v.final_distance[k] : distance[k]);
    v.distance[k] = distance[k];
    if (!r) continue;
    ended.append(py::make_tuple(k, FinalObservation(v, k), v.final_distance[k],
                                episode::EpisodeJson(*r, -1)));
    v.seeds[k] = next[k];
  }
  return py::make_tuple(now.Tuple(), now.distance, progress, ran, terminated, truncated, ended);
}

void BindVectorEnv(py::module_& m) {
  py::class_<PyVectorEnv>(m, "VectorStepEnv", "n StepEnvs stepped together in C++ threads.")
      .def(py::init<Loaded, const std::string&, int, int, int, int>(), py::arg("scenario"),
           py::arg("action"), py::arg("window_cells"), py::arg("n"), py::arg("threads"),
           py::arg("max_tracks") = 0)
      .def("reset",
           [](PyVectorEnv& v, const std::vector<std::uint64_t>& seeds) {
             if (static_cast<int>(seeds.size()) != v.env.size())
               throw py::value_error("reset needs one seed per env");
             Arrays now(v.env.size(), v.beams, v.cells, v.max_tracks);
             const VectorStepEnv::Output out = OutputOf(now, v);
             {
               py::gil_scoped_release release;
               v.env.Reset(seeds);
               v.env.Observe(out);
             }
             v.seeds = seeds;
             std::copy_n(now.distance.data(), v.env.size(), v.distance.begin());
             return py::make_tuple(now.Tuple(), now.distance);
           })
      .def("step", &VectorStep, py::arg("actions"),
           "Steps every env (autoreset: the next seed is the previous + n); see VectorStep.")
      .def("expert_actions",
           [](PyVectorEnv& v) {
             py::array_t<double> a({v.env.size(), 2});
             for (int k = 0; k < v.env.size(); ++k) {
               const auto e = v.env.env(k).ExpertAction();
               a.mutable_at(k, 0) = e[0];
               a.mutable_at(k, 1) = e[1];
             }
             return a;
           })
      .def_property_readonly("seeds", [](const PyVectorEnv& v) { return SeedArray(v.seeds); })
      .def_property_readonly("size", [](const PyVectorEnv& v) { return v.env.size(); });
}

/// The benchmark's C++ loop (tools/bench/python_env), in this process: `steps` steps of a
/// StepEnv replaying actions[seed - 1] on each seed 1, 2, ..., resetting at each episode's
/// end; steps per second.
double ReplayBench(const Loaded& loaded, const std::vector<py::array_t<double>>& actions, long steps) {
  std::vector<std::vector<std::array<double, 2>>> replay;
  for (const auto& a : actions) {
    if (a.ndim() != 2 || a.shape(1) != 2) throw py::value_error("actions must be (k, 2) arrays");
    auto& r = replay.emplace_back();
    for (py::ssize_t k = 0; k < a.shape(0); ++k) r.push_back({a.at(k, 0), a.at(k, 1)});
  }
  if (replay.empty()) throw py::value_error("no actions");
  py::gil_scoped_release release;
  StepEnv env(loaded, {});
  std::size_t seed = 1, k = 0;
  env.Reset(seed);
  const auto started = std::chrono::steady_clock::now();
  for (long t = 0; t < steps; ++t) {
    const auto& a = replay[seed - 1][std::min(k++, replay[seed - 1].size() - 1)];
    if (const auto s = env.Step(a[0], a[1]); s.terminated || s.truncated) {
      seed = seed % replay.size() + 1;
      k = 0;
      env.Reset(seed);
    }
  }
  return steps / std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
}

}  // namespace

void BindEnv(py::module_& m) {
  BindStepEnv(m);
  BindVectorEnv(m);
  m.def("_replay_bench", &ReplayBench, py::arg("scenario"), py::arg("actions"), py::arg("steps"),
        "tools/bench/python_env's C++ loop.");
}

}  // namespace navbed::python
