#pragma once
/// `navbed run SCENARIO [--seed N] [--json FILE] [--trace FILE.csv] [--set key=value]...
/// [--require-arrival] [--video FILE.mp4] [--view top|chase] [--size WxH] [--fps N]
/// [--speed X] [--snapshot FILE.png] [--snapshot-at T] [--figure FILE.png]`: runs one episode
/// headless (DESIGN.md contract) and prints a one-line summary on stderr; renders it on the
/// sim clock when asked (X seconds of sim time per second of video). Output files are written
/// to a temporary name and renamed when complete. Exit 0, or 1 when --require-arrival is given
/// and the robot did not arrive, or 2 on bad input.
///
/// `navbed render SCENARIO --png FILE [--seed N] [--view] [--size] [--set k=v]...`: the
/// initial state with the global plan.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace navbed::cli {

struct RunOptions {
  std::string scenario;
  std::optional<std::uint64_t> seed;  ///< default: the scenario's seed
  std::string json_file;
  std::string trace_file;
  std::vector<std::string> overrides;
  bool require_arrival = false;
  // Rendering.
  std::string video_file;
  std::string view = "top";
  std::string size = "1280x720";
  double fps = 30.0;
  double speed = 1.0;
  std::string snapshot_file;
  std::optional<double> snapshot_at_s;
  std::string figure_file;
  std::string replay_file;  ///< --replay: the episode as one self-contained HTML page
};

int RunRun(const RunOptions& options);

struct RenderOptions {
  std::string scenario;
  std::optional<std::uint64_t> seed;
  std::string png_file;
  std::string view = "top";
  std::string size = "1280x720";
  std::vector<std::string> overrides;
};

int RunRender(const RenderOptions& options);

}  // namespace navbed::cli
