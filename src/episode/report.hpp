#pragma once
/// `navbed report`: batch records (JSON Lines) merged into one table, one row per group.
/// Per row: episodes; success (arrived without a collision), collision and timeout rates
/// each with a Wilson 95 % interval; time to goal over successes with a bootstrap 95 %
/// interval, and beside it SCT (success-weighted time: the mean over every episode of
/// success x t* / max(t, t*), t* the time-optimal traversal of the shortest path), which does
/// not hide failures; path length and efficiency; the 5th percentile of the minimum
/// clearance; integrated squared jerk; the worst control-cycle p99; replans; non-stoppable
/// cycles; the share of episodes with a collision the robot was at fault for (it moved into
/// the obstacle), beside all collisions. A paired comparison of two variants on the same scenario and seed adds McNemar's
/// exact test for success and the mean paired time difference with a bootstrap interval.

#include <string>
#include <vector>

namespace navbed::episode {

struct ReportOptions {
  std::vector<std::string> files;
  /// Record fields to group by ("scenario", "variant.planner.global", ...); default:
  /// scenario and the whole variant.
  std::vector<std::string> group_by;
  std::string format = "md";  ///< md | csv | json
  std::string pair;           ///< "KEY=A,B": compare variant KEY = A against KEY = B
  /// When set, also writes SVG charts there: success.svg (success rate with its interval per
  /// group), time.svg (time to goal per group: box and whiskers over the successes) and
  /// success_by_obstacles.svg (success rate against the number of unknown obstacles).
  std::string plots_dir;
  /// Records that repeat a job (the same job key: scenario, variant, seed), as two batches on
  /// one file or overlapping shard files give: "error" refuses them, saying how many and where
  /// the first repeat is (exit 2); "first" keeps the first of each and says on stderr how many
  /// it dropped. Counting one episode twice would narrow every interval.
  std::string duplicates = "error";
  /// When set, also writes DIR/index.html, one self-contained page (see WriteHtmlReport), with
  /// every record in DIR/records/job-N.json and the failure videos found in `videos_dir`
  /// (navbed batch --video-dir) copied to DIR/videos/.
  std::string html_dir;
  std::string videos_dir;
};

/// The report as text. InputError for a file that is missing or not JSON Lines (naming its
/// line), an unknown format, or a malformed --pair.
std::string Report(const ReportOptions& options);

}  // namespace navbed::episode
