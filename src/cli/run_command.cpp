#include "cli/run_command.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/interrupt.hpp"
#include "core/error.hpp"
#include "core/file_io.hpp"
#include "episode/episode_io.hpp"
#include "episode/replay.hpp"
#include "render/image_io.hpp"
#include "render/renderer.hpp"
#include "scenario/scenario_io.hpp"

namespace navbed::cli {
namespace {

// Fails before the episode runs when an output cannot be written.
void CheckWritable(const std::string& path, const char* flag) {
  if (!path.empty()) CheckCanWriteOrThrow(path, flag);
}

struct Size {
  int width = 0, height = 0;
};

Size ParseSize(const std::string& text, const char* flag) {
  int w = 0, h = 0;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%dx%d%c", &w, &h, &extra) != 2 || w < 16 || h < 16 || w > 8192 || h > 8192) {
    throw InputError(Problem{SourceLocation{flag, 0, 0}, "", text, "must be WxH with each side in 16..8192"});
  }
  return Size{w, h};
}

// Lays four panels out two by two.
std::vector<std::uint8_t> Tile(const std::vector<std::vector<std::uint8_t>>& panels, int w, int h) {
  std::vector<std::uint8_t> out(static_cast<std::size_t>(4) * w * h * 4);
  for (std::size_t p = 0; p < panels.size() && p < 4; ++p) {
    const int ox = static_cast<int>(p % 2) * w, oy = static_cast<int>(p / 2) * h;
    for (int y = 0; y < h; ++y) {
      std::copy_n(panels[p].data() + static_cast<std::size_t>(y) * w * 4, static_cast<std::size_t>(w) * 4,
                  out.data() + (static_cast<std::size_t>(oy + y) * 2 * w + ox) * 4);
    }
  }
  return out;
}

// The paper's Figure 5: before the unknown obstacles are added, while bypassing (1 s after the
// first replan), after bypassing (2 s after the last), and at the end. One run finds the
// times, a second (the same run: deterministic) draws them. False when a Ctrl-C stopped the
// second run (nothing written then).
bool WriteFigure(const std::string& path, const scenario::LoadedScenario& loaded, std::uint64_t seed,
                 const episode::EpisodeResult& first, Size panel, render::ViewMode view) {
  double first_replan = -1, last_replan = -1;
  for (const episode::EpisodeEvent& e : first.events) {
    if (e.kind != "replan") continue;
    if (first_replan < 0) first_replan = e.t_s;
    last_replan = e.t_s;
  }
  const double end = first.time_s;
  const double bypassing = first_replan >= 0 ? std::min(first_replan + 1.0, end) : 0.33 * end;
  const double after = last_replan >= 0 ? std::min(std::max(last_replan + 2.0, bypassing + 1.0), end) : 0.66 * end;
  render::Renderer renderer(panel.width, panel.height);
  std::vector<std::vector<std::uint8_t>> panels;
  const char* captions[] = {"a) before the unknown obstacles", "b) bypassing", "c) after bypassing", "d) "};
  const auto draw = [&](render::SceneInput in, std::size_t k) {
    std::string caption = captions[k];
    if (k == 0) {
      in.unknown_cells.clear();  // not there yet
      in.unknown_sensed.clear();
      in.candidates.clear();
    }
    if (k == 3) caption += in.outcome;
    render::Scene scene = render::BuildScene(in, render::SceneOptions{true, k != 0, k != 0});
    scene.overlay.insert(scene.overlay.begin(), caption);
    if (k == 3) scene.overlay.pop_back();  // the caption says it
    panels.push_back(renderer.Draw(scene, view));
  };
  episode::EpisodeObserver observer;
  observer.at_times_s = {0.0, bypassing, after};
  observer.on_frame = [&](const render::SceneInput& in, bool) {
    if (panels.size() < 3) draw(in, panels.size());
  };
  observer.on_end = [&](const render::SceneInput& in) {
    while (panels.size() < 3) draw(in, panels.size());
    draw(in, 3);
  };
  // Interrupted, it leaves no figure; on_end has not drawn its panel then.
  if (episode::RunEpisode(loaded, seed, &observer, Interrupted).outcome == "interrupted") return false;
  render::WritePng(path, Tile(panels, panel.width, panel.height), 2 * panel.width, 2 * panel.height);
  return true;
}

}  // namespace

int RunRender(const RenderOptions& options) {
  CheckWritable(options.png_file, "--png");
  const Size size = ParseSize(options.size, "--size");
  const render::ViewMode view = render::ParseViewMode(options.view, "--view");
  std::vector<scenario::Override> overrides;
  for (const std::string& text : options.overrides) overrides.push_back({text});
  scenario::LoadedScenario loaded = scenario::LoadScenario(options.scenario, overrides);
  const std::uint64_t seed = options.seed.value_or(loaded.scenario.seed);
  // One physics step is enough: the first frame is the initial state after the first plan,
  // scan and control cycle.
  loaded.scenario.sim.time_limit_s = 1.0 / loaded.scenario.sim.physics_hz;
  render::Renderer renderer(size.width, size.height);
  std::vector<std::uint8_t> pixels;
  episode::EpisodeObserver observer;
  observer.at_times_s = {0.0};
  observer.on_frame = [&](const render::SceneInput& in, bool) {
    if (pixels.empty()) pixels = renderer.Draw(render::BuildScene(in), view);
  };
  const episode::EpisodeResult r = episode::RunEpisode(loaded, seed, &observer);
  if (pixels.empty()) {  // no path: draw the map, the start and the goal
    throw InputError(
        Problem{SourceLocation{options.scenario, 0, 0}, "", "",
                "no global path from the start to the goal (" + ToString(r.outcome) + ")"});
  }
  render::WritePng(options.png_file, pixels, size.width, size.height);
  return 0;
}

namespace {

/// The options' own problems, and every output probed, before anything runs (exit 2).
void CheckRunOptions(const RunOptions& options) {
  CheckWritable(options.json_file, "--json");
  CheckWritable(options.trace_file, "--trace");
  CheckWritable(options.video_file, "--video");
  CheckWritable(options.snapshot_file, "--snapshot");
  CheckWritable(options.figure_file, "--figure");
  CheckWritable(options.replay_file, "--replay");
  ParseSize(options.size, "--size");
  render::ParseViewMode(options.view, "--view");
  if (!(options.speed > 0.0 && options.speed <= 1000.0)) {
    throw InputError(Problem{SourceLocation{"--speed", 0, 0}, "", std::to_string(options.speed), "must be in (0, 1000]"});
  }
  if (options.snapshot_at_s && options.snapshot_file.empty()) {
    throw InputError(Problem{SourceLocation{"--snapshot-at", 0, 0}, "", "", "needs --snapshot FILE.png"});
  }
}

/// The one-line summary on stderr, with the outcome's detail and the overruns when any.
void PrintSummary(const episode::EpisodeResult& r) {
  std::fprintf(stderr,
               "%s seed %llu: %s after %.1f s, %.2f m travelled (shortest %.2f m), min clearance "
               "%.3f m, %d replans, %d recoveries, %d collisions, control p99 %.3f ms, %.0fx real "
               "time\n",
               r.scenario.c_str(), static_cast<unsigned long long>(r.seed),
               ToString(r.outcome).c_str(), r.time_s, r.path_length_m, r.shortest_path_m,
               r.min_clearance_m, r.replans, r.recoveries, r.collisions, r.control_ms_p99,
               r.real_time_factor);
  if (!r.outcome_detail.empty())
    std::fprintf(stderr, "%s: %s\n", ToString(r.outcome).c_str(), r.outcome_detail.c_str());
  if (r.control_overruns > 0) {
    std::fprintf(stderr, "%d control cycles took longer than the control period\n",
                 r.control_overruns);
  }
}

}  // namespace

int RunRun(const RunOptions& options) {
  // Ctrl-C from here on ends the episode at the next control cycle; a partial run is no
  // result, so nothing is written (the encoder is killed and its hidden partial file removed).
  CatchInterrupts();
  CheckRunOptions(options);
  const bool rendering = !options.video_file.empty() || !options.snapshot_file.empty();
  const Size size = ParseSize(options.size, "--size");
  const render::ViewMode view = render::ParseViewMode(options.view, "--view");
  std::vector<scenario::Override> overrides;
  for (const std::string& text : options.overrides) overrides.push_back({text});
  const scenario::LoadedScenario loaded = scenario::LoadScenario(options.scenario, overrides);
  const std::uint64_t seed = options.seed.value_or(loaded.scenario.seed);
  // The video writer starts ffmpeg before the run, so that a missing ffmpeg or a bad size is
  // reported at once and nothing is written.
  std::unique_ptr<render::VideoWriter> video;
  if (!options.video_file.empty()) {
    video = std::make_unique<render::VideoWriter>(options.video_file, size.width, size.height, options.fps);
  }
  std::unique_ptr<render::Renderer> renderer;
  if (rendering) renderer = std::make_unique<render::Renderer>(size.width, size.height);
  std::vector<std::uint8_t> snapshot;
  episode::EpisodeObserver observer;
  if (video) observer.frame_period_s = options.speed / options.fps;
  if (options.snapshot_at_s) observer.at_times_s = {*options.snapshot_at_s};
  observer.on_frame = [&](const render::SceneInput& in, bool periodic) {
    const std::vector<std::uint8_t>& pixels = renderer->Draw(render::BuildScene(in), view);
    if (periodic && video) video->Write(pixels);
    if (!periodic) snapshot = pixels;
  };
  observer.on_end = [&](const render::SceneInput& in) {
    if (!options.snapshot_file.empty() && !options.snapshot_at_s) snapshot = renderer->Draw(render::BuildScene(in), view);
  };
  episode::ReplayRecorder replay;
  if (!options.replay_file.empty()) {
    observer.on_control_cycle = [&](const render::SceneInput& in) { replay.OnFrame(in); };
  }
  const bool observing = rendering || !options.replay_file.empty();
  const episode::EpisodeResult r =
      episode::RunEpisode(loaded, seed, observing ? &observer : nullptr, Interrupted);
  if (r.outcome == "interrupted") {
    video.reset();
    std::fprintf(stderr, "run: interrupted at t = %.1f s of the episode; nothing written; run the same command "
                 "again for the whole episode\n", r.time_s);
    return kExitInterrupted;
  }
  if (video) video->Finish();
  if (!options.snapshot_file.empty()) {
    if (snapshot.empty()) {
      throw InputError(Problem{SourceLocation{"--snapshot-at", 0, 0}, "", std::to_string(*options.snapshot_at_s),
                               "the episode ended at " + std::to_string(r.time_s) + " s, before it"});
    }
    render::WritePng(options.snapshot_file, snapshot, size.width, size.height);
  }
  bool figure_skipped = false;
  if (!options.figure_file.empty()) {
    const Size panel = options.size == "1280x720" ? Size{640, 640} : size;
    figure_skipped = !WriteFigure(options.figure_file, loaded, seed, r, panel, view);
    if (figure_skipped) std::fprintf(stderr, "run: interrupted while drawing the figure; no figure written\n");
  }

  if (!options.json_file.empty()) WriteFileAtomically(options.json_file, episode::EpisodeJson(r) + "\n");
  if (!options.replay_file.empty()) WriteFileAtomically(options.replay_file, replay.Html(r));
  if (!options.trace_file.empty()) WriteFileAtomically(options.trace_file, episode::TraceCsv(r));
  PrintSummary(r);
  if (figure_skipped) return kExitInterrupted;
  return options.require_arrival && r.outcome != "arrived" ? 1 : 0;
}

}  // namespace navbed::cli
