#pragma once
/// `navbed run --replay FILE.html`: one self-contained page per episode (no network, no files
/// beside it): the map, the executed path, and a time slider with play/pause that shows, at
/// each control cycle, the robot and its footprint, the lidar returns, the rolling window, the
/// global path and key points, the local planner's chosen arc and its candidate arcs coloured
/// by cost (every fifth cycle, to keep the size down), the moving obstacles with their tracks
/// (the last 10 s) and velocities, and the event log as marks on the timeline that jump there.
///
/// The recorder is an EpisodeObserver's frame callback at the control period: the run is the
/// same with or without it. Data are stored in centimetres as integers; a 120 s episode at
/// 10 Hz is about 1-2 MB. The page reads `#frame=N` or `#frame=end` from its address (tests
/// and links use it) and writes what it shows into data attributes of <body>
/// (data-frame, data-robot: "x y" in m), and data-errors with any script error.

#include <string>
#include <vector>

#include "render/scene.hpp"

namespace navbed::episode {

struct EpisodeResult;

class ReplayRecorder {
 public:
  /// Records one frame (call at every control cycle).
  void OnFrame(const render::SceneInput& in);
  /// The page for `result` (its events and outcome) with every frame recorded.
  std::string Html(const EpisodeResult& result) const;
  std::size_t frames() const { return frames_.size(); }

 private:
  std::string static_json_;           ///< the map, start, goal: from the first frame
  std::vector<std::string> frames_;   ///< one JSON object per frame
  std::vector<std::string> paths_;    ///< each distinct global path, JSON array
  std::vector<std::string> keys_;     ///< each distinct key-point list
  std::vector<Vec2> last_path_, last_keys_;
};

}  // namespace navbed::episode
