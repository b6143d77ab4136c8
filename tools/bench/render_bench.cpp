// Rendering speed (issue "Offscreen rendering"), in one run:
//  - frames per second drawn (render + glFinish) of the paper world's top and chase views at
//    1280x720 and 640x480, a frame taken mid-episode (candidates, beams, window, paths);
//  - frames per second drawn and piped to ffmpeg (x264 veryfast) at those sizes;
//  - the wall time of a whole 60 s episode's video (paper fusion scenario, 30 fps);
//  - a 512x512 Moving AI map (random512-10-0, 0.25 m cells) top view at 1280x720, the static
//    grid as merged rectangles.
//
//   build/release/tools/bench/render_bench

#include <chrono>
#include <cstdio>
#include <string>

#include "episode/episode_runner.hpp"
#include "map/map_io.hpp"
#include "map/rectangles.hpp"
#include "render/image_io.hpp"
#include "render/renderer.hpp"
#include "scenario/scenario_io.hpp"

using namespace navbed;
using Clock = std::chrono::steady_clock;

namespace {

double Seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

double DrawFps(render::Renderer& renderer, const render::Scene& scene, render::ViewMode view, int frames) {
  for (int k = 0; k < 3; ++k) renderer.Draw(scene, view);  // llvmpipe compiles its shaders first
  const auto started = Clock::now();
  for (int k = 0; k < frames; ++k) renderer.Draw(scene, view);
  return frames / Seconds(started);
}

double EncodeFps(render::Renderer& renderer, const render::Scene& scene, int frames) {
  const auto started = Clock::now();
  render::VideoWriter video("/tmp/navbed_render_bench.mp4", renderer.width(), renderer.height(), 30);
  for (int k = 0; k < frames; ++k) video.Write(renderer.Draw(scene, render::ViewMode::kTop));
  video.Finish();
  return frames / Seconds(started);
}

}  // namespace

int main() {
  const std::string root = NAVBED_SOURCE_DIR;
  scenario::LoadedScenario loaded = scenario::LoadScenario(root + "/scenarios/paper/fusion_unknown_obstacles.yaml");
  // A frame from the middle of an episode.
  render::SceneInput middle;
  episode::EpisodeObserver grab;
  grab.at_times_s = {10.0};
  grab.on_frame = [&](const render::SceneInput& in, bool) { middle = in; };
  episode::RunEpisode(loaded, 7, &grab);
  const render::Scene scene = render::BuildScene(middle);
  std::printf("| what | 1280x720 | 640x480 |\n|---|---|---|\n");
  {
    render::Renderer big(1280, 720), small(640, 480);
    std::printf("| paper world, top view: frames/s drawn | %.0f | %.0f |\n", DrawFps(big, scene, render::ViewMode::kTop, 200),
                DrawFps(small, scene, render::ViewMode::kTop, 200));
    std::printf("| paper world, chase view: frames/s drawn | %.0f | %.0f |\n", DrawFps(big, scene, render::ViewMode::kChase, 200),
                DrawFps(small, scene, render::ViewMode::kChase, 200));
    std::printf("| paper world, top view: frames/s drawn and encoded (x264 veryfast) | %.0f | %.0f |\n",
                EncodeFps(big, scene, 300), EncodeFps(small, scene, 300));
  }
  // Whole videos: a 60 s episode at 30 fps (1800 frames), the runner driving the renderer.
  loaded.scenario.sim.time_limit_s = 60.0;
  double wall[2] = {0, 0};
  long frames[2] = {0, 0};
  const int sizes[2][2] = {{1280, 720}, {640, 480}};
  for (int k = 0; k < 2; ++k) {
    const auto started = Clock::now();
    render::Renderer renderer(sizes[k][0], sizes[k][1]);
    render::VideoWriter video("/tmp/navbed_render_bench.mp4", sizes[k][0], sizes[k][1], 30);
    episode::EpisodeObserver observer;
    observer.frame_period_s = 1.0 / 30;
    observer.on_frame = [&](const render::SceneInput& in, bool) {
      video.Write(renderer.Draw(render::BuildScene(in), render::ViewMode::kTop));
    };
    // Seed 7 arrives after 42 s; the goal is moved out of reach so the episode lasts 60 s.
    scenario::LoadedScenario long_run = loaded;
    long_run.scenario.goal.tolerance_m = 0.01;
    long_run.scenario.goal.x_m = 18.2;
    episode::RunEpisode(long_run, 7, &observer);
    video.Finish();
    frames[k] = video.frames();
    wall[k] = Seconds(started);
  }
  std::printf("| 60 s episode to MP4 at 30 fps: wall s (frames) | %.1f (%ld) | %.1f (%ld) |\n", wall[0], frames[0],
              wall[1], frames[1]);
  std::remove("/tmp/navbed_render_bench.mp4");
  // A large map.
  map::MapLoadOptions options;
  options.resolution_m = 0.25;
  const map::OccupancyGrid grid = map::LoadMap(root + "/assets/maps/movingai/random512-10-0.map", options);
  const std::vector<map::CellRect> rects = map::MergeBlockedCells(grid);
  render::SceneInput large;
  large.origin_m = grid.origin_m();
  large.resolution_m = grid.resolution_m();
  large.width = grid.width();
  large.height = grid.height();
  large.static_rects = &rects;
  large.robot = Pose2{Vec2(64, 64), 0.0};
  large.goal_m = Vec2(100, 100);
  render::Renderer big(1280, 720);
  const render::Scene large_scene = render::BuildScene(large, render::SceneOptions{false, true, true});
  std::printf("| random512-10-0 (%zu blocked cells as %zu rectangles), top view: frames/s drawn | %.0f | - |\n",
              grid.BlockedCount(), rects.size(), DrawFps(big, large_scene, render::ViewMode::kTop, 50));
  std::printf("\nGL_RENDERER: %s\n", big.gl_renderer().c_str());
  return 0;
}
