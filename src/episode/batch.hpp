#pragma once
/// Batch runs (`navbed batch`): the cross product of scenario files, seeds and variants, on a
/// pool of worker threads, each finished episode appended to a JSON Lines file as one complete
/// line. Every episode owns its world and its seeded streams, so the records do not depend on
/// the number of workers or on the order they finish in (only the line order does).
///
/// Jobs are numbered scenario-major, then variant, then seed; a shard K/N runs the jobs whose
/// number is K modulo N. A record carries `job`, `job_key` (scenario file | variant | seed),
/// `scenario_file`, `variant` (its key=value settings) and `t_star_s` (the time-optimal
/// traversal of the shortest path under the robot's speed and acceleration limits) beside the
/// episode's own fields. Resuming: jobs whose key is already in the output are skipped, and a
/// last line without its newline (a killed run) is cut off first.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "episode/episode_runner.hpp"
#include "scenario/scenario.hpp"

namespace navbed::episode {

struct BatchOptions {
  std::vector<std::string> scenarios;
  std::uint64_t first_seed = 1, last_seed = 1;
  int jobs = 0;                                  ///< worker threads; 0: the number of cores
  std::vector<std::string> vary;                 ///< "key=v1,v2,..." each
  /// Named combinations instead of (or crossed with) --vary: "k1=v1;k2=v2" each.
  std::vector<std::string> variants;
  std::vector<std::string> overrides;            ///< "key=value" for every job
  std::string out;                               ///< the JSON Lines file
  int shard = 0, shards = 1;                     ///< run jobs with number % shards == shard
  /// "failures": after the batch, render a video of every episode that did not arrive
  /// collision-free into video_dir, named <scenario>_<settings>_seed<N>.mp4, the settings being
  /// the job's (JobSettings: the --set overrides and the variant's; "base" for none), so that
  /// `navbed run SCENARIO --seed N --set ...` with them replays it. Empty: none.
  std::string videos_of;
  std::string video_dir;
};

/// Runs one episode rendered to an MP4 (top view, 1280x720, 30 fps, real time) and returns
/// its result; `options` as RunEpisode's (its observer is the video's).
EpisodeResult WriteEpisodeVideo(const scenario::LoadedScenario& loaded, std::uint64_t seed,
                                const std::string& path, EpisodeOptions options = {});

struct BatchJob {
  std::size_t number = 0;
  std::size_t scenario = 0;  ///< index into BatchOptions::scenarios
  std::size_t variant = 0;   ///< index into the variants
  std::uint64_t seed = 0;
  std::string key;           ///< scenario file | variant text | seed
};

/// The variants: each of `variants` ("k1=v1;k2=v2"; none: one empty variant) crossed with the
/// values of every `vary` entry ("key=v1,v2"), each a list of "key=value" overrides. InputError for a
/// malformed entry (naming --vary).
std::vector<std::vector<std::string>> Variants(const std::vector<std::string>& vary,
                                              const std::vector<std::string>& variants = {});

/// Each job's settings: the --set overrides, then a variant's (Variants()), which win where
/// both set a key. They are the job's key (so a file resumed with other --set values runs its
/// jobs anew) and its record's "variant" (so `navbed report` groups by them).
std::vector<std::vector<std::string>> JobSettings(const BatchOptions& options);

/// Every job of the batch, in number order (before sharding).
std::vector<BatchJob> PlanJobs(const BatchOptions& options);

/// "12-40" or "7"; InputError naming --seeds otherwise.
std::pair<std::uint64_t, std::uint64_t> ParseSeedRange(const std::string& text);
/// "K/N" with 0 <= K < N; InputError naming --shard otherwise.
std::pair<int, int> ParseShard(const std::string& text);

struct BatchProgress {
  std::size_t done = 0, total = 0, failed = 0, skipped = 0;
  double elapsed_s = 0.0;
  bool interrupted = false;  ///< `stop` said so before every job ran
};

/// Runs the batch. `progress` (optional) is called after every finished episode, from the
/// thread that finished it, under the writer's lock. `stop` (optional) is asked before each
/// job: once it says true no new job starts, the running ones finish and are written, and
/// the counts say `interrupted` (running the same batch again resumes). Returns the counts.
BatchProgress RunBatch(const BatchOptions& options,
                       const std::function<void(const BatchProgress&)>& progress = {},
                       const std::function<bool()>& stop = {});

/// The file name (no folder, no extension) of a failure video (`--videos-of failures`): the
/// scenario file's stem, the variant's settings and the seed, with anything but letters,
/// digits, '_', '-' and '.' replaced by '-'.
std::string FailureVideoName(const std::string& scenario_file,
                             const std::vector<std::string>& settings, std::uint64_t seed);
/// The same from a record's job_key ("scenario file|k1=v1;k2=v2|seed"); empty when it is not one.
std::string FailureVideoNameOfJob(const std::string& job_key);

}  // namespace navbed::episode
