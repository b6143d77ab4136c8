#include "episode/batch.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "core/check.hpp"
#include "core/error.hpp"
#include "episode/episode_io.hpp"
#include "episode/episode_runner.hpp"
#include "render/image_io.hpp"
#include "render/renderer.hpp"
#include "scenario/scenario_io.hpp"

namespace navbed::episode {
namespace {

[[noreturn]] void Fail(const std::string& where, const std::string& value, const std::string& rule) {
  throw InputError(Problem{SourceLocation{where, 0, 0}, "", value, rule});
}

std::string Join(const std::vector<std::string>& parts, const char* separator) {
  std::string out;
  for (std::size_t k = 0; k < parts.size(); ++k) out += (k ? separator : "") + parts[k];
  return out;
}

// The time-optimal traversal of a path of length L from rest to rest under speed v and
// acceleration a: a trapezoid, or a triangle when L < v^2 / a.
double TimeOptimal(double length_m, double v, double a) {
  if (length_m <= 0.0) return 0.0;
  if (length_m >= v * v / a) return length_m / v + v / a;
  return 2.0 * std::sqrt(length_m / a);
}

// The keys of the complete lines of `path`; a trailing partial line is cut off.
std::set<std::string> ReadDone(const std::string& path) {
  std::set<std::string> done;
  std::ifstream in(path, std::ios::binary);
  if (!in) return done;
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  const std::size_t end = text.rfind('\n');
  const std::size_t complete = end == std::string::npos ? 0 : end + 1;
  if (complete != text.size()) {
    if (::truncate(path.c_str(), static_cast<off_t>(complete)) != 0) {
      Fail(path, "", std::string("cannot cut off its partial last line: ") + std::strerror(errno));
    }
  }
  std::istringstream lines(text.substr(0, complete));
  int number = 0;
  for (std::string line; std::getline(lines, line);) {
    ++number;
    if (line.empty()) continue;
    const nlohmann::json record = nlohmann::json::parse(line, nullptr, false);
    if (record.is_discarded() || !record.contains("job_key")) {
      throw InputError(Problem{SourceLocation{path, number, 1}, "", "", "not a navbed batch record; refusing to append to it"});
    }
    done.insert(record["job_key"].get<std::string>());
  }
  return done;
}

}  // namespace

std::vector<std::vector<std::string>> Variants(const std::vector<std::string>& vary,
                                              const std::vector<std::string>& named) {
  std::vector<std::vector<std::string>> variants;
  for (const std::string& entry : named) {
    std::vector<std::string> settings;
    std::stringstream list(entry);
    for (std::string setting; std::getline(list, setting, ';');) {
      const std::size_t eq = setting.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 >= setting.size()) Fail("--variant", entry, "must be k1=v1;k2=v2");
      settings.push_back(setting);
    }
    variants.push_back(std::move(settings));
  }
  if (variants.empty()) variants.push_back({});
  for (const std::string& entry : vary) {
    const std::size_t eq = entry.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 >= entry.size()) Fail("--vary", entry, "must be key=v1,v2,...");
    const std::string key = entry.substr(0, eq);
    std::vector<std::string> values;
    std::stringstream list(entry.substr(eq + 1));
    for (std::string value; std::getline(list, value, ',');) {
      if (value.empty()) Fail("--vary", entry, "has an empty value");
      values.push_back(value);
    }
    std::vector<std::vector<std::string>> next;
    for (const auto& base : variants) {
      for (const std::string& value : values) {
        std::vector<std::string> v = base;
        v.push_back(key + "=" + value);
        next.push_back(std::move(v));
      }
    }
    variants = std::move(next);
  }
  return variants;
}

std::vector<std::vector<std::string>> JobSettings(const BatchOptions& options) {
  std::vector<std::vector<std::string>> settings = Variants(options.vary, options.variants);
  for (std::vector<std::string>& variant : settings)
    variant.insert(variant.begin(), options.overrides.begin(), options.overrides.end());
  return settings;
}

std::vector<BatchJob> PlanJobs(const BatchOptions& options) {
  const auto variants = JobSettings(options);
  std::vector<BatchJob> jobs;
  for (std::size_t s = 0; s < options.scenarios.size(); ++s) {
    for (std::size_t v = 0; v < variants.size(); ++v) {
      for (std::uint64_t seed = options.first_seed; seed <= options.last_seed; ++seed) {
        BatchJob job{jobs.size(), s, v, seed, ""};
        job.key = options.scenarios[s] + "|" + Join(variants[v], ";") + "|" + std::to_string(seed);
        jobs.push_back(std::move(job));
      }
    }
  }
  return jobs;
}

std::pair<std::uint64_t, std::uint64_t> ParseSeedRange(const std::string& text) {
  unsigned long long a = 0, b = 0;
  char extra = 0;
  const int n = std::sscanf(text.c_str(), "%llu-%llu%c", &a, &b, &extra);
  if (n == 1 && text.find('-') == std::string::npos) b = a;
  else if (n != 2) Fail("--seeds", text, "must be A-B (or one seed)");
  if (b < a || b - a >= 10'000'000) Fail("--seeds", text, "must be A-B with A <= B and at most 10 million seeds");
  return {a, b};
}

std::pair<int, int> ParseShard(const std::string& text) {
  int k = -1, n = 0;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &k, &n, &extra) != 2 || n < 1 || k < 0 || k >= n) {
    Fail("--shard", text, "must be K/N with 0 <= K < N");
  }
  return {k, n};
}

EpisodeResult WriteEpisodeVideo(const scenario::LoadedScenario& loaded, std::uint64_t seed,
                                const std::string& path, EpisodeOptions options) {
  render::VideoWriter video(path, 1280, 720, 30.0);
  render::Renderer renderer(1280, 720);
  EpisodeObserver observer;
  observer.frame_period_s = 1.0 / 30.0;
  observer.on_frame = [&](const render::SceneInput& in, bool) {
    video.Write(renderer.Draw(render::BuildScene(in), render::ViewMode::kTop));
  };
  options.observer = &observer;
  EpisodeResult result = RunEpisode(loaded, seed, std::move(options));
  video.Finish();
  return result;
}

namespace {

/// The process holding a flock on the file of `fd` (from /proc/locks), or 0 when unknown.
long LockHolder(int fd) {
  struct stat st {};
  if (::fstat(fd, &st) != 0) return 0;
  std::ifstream locks("/proc/locks");
  for (std::string line; std::getline(locks, line);) {
    // "1: FLOCK  ADVISORY  WRITE 1234 08:01:5678 0 EOF": pid, then major:minor:inode.
    std::istringstream fields(line);
    std::string number, kind, mode, access, device;
    long pid = 0;
    if (!(fields >> number >> kind >> mode >> access >> pid >> device) || kind != "FLOCK") continue;
    unsigned major_id = 0, minor_id = 0;
    unsigned long inode = 0;
    if (std::sscanf(device.c_str(), "%x:%x:%lu", &major_id, &minor_id, &inode) == 3 &&
        inode == st.st_ino && major_id == major(st.st_dev) && minor_id == minor(st.st_dev) &&
        pid != ::getpid()) {
      return pid;
    }
  }
  return 0;
}

/// The output file opened for appending under an exclusive lock held until it is closed:
/// a second batch on the same file (a resubmitted task whose first run is still alive, say)
/// would write every job twice. Exit 2 naming the file and the other process.
int OpenLocked(const std::string& out) {
  const int fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) Fail(out, "", std::string("cannot open for appending: ") + std::strerror(errno));
  if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return fd;
  const int error = errno;
  const long holder = error == EWOULDBLOCK ? LockHolder(fd) : 0;
  ::close(fd);
  if (error != EWOULDBLOCK) Fail(out, "", std::string("cannot lock: ") + std::strerror(error));
  Fail(out, "",
       "is being written by another navbed batch (" +
           (holder > 0 ? "process " + std::to_string(holder) : std::string("another process")) +
           "); wait for it to finish, or write to another --out");
  return -1;
}

/// Closes a descriptor when it goes out of scope (the lock goes with it).
struct ClosesFd {
  int fd;
  ~ClosesFd() { ::close(fd); }
};

/// The flags' own problems, before anything is loaded (exit 2).
void CheckBatchOptions(const BatchOptions& options) {
  if (!options.videos_of.empty() && options.videos_of != "failures") Fail("--videos-of", options.videos_of, "must be failures");
  if (!options.videos_of.empty()) {
    if (options.video_dir.empty()) Fail("--video-dir", "", "is required with --videos-of");
    if (render::FindOnPath("ffmpeg").empty()) Fail("--videos-of", "", "needs the ffmpeg program on PATH (Debian package ffmpeg)");
    std::error_code ignored;
    std::filesystem::create_directories(options.video_dir, ignored);
    if (!std::filesystem::is_directory(options.video_dir)) Fail("--video-dir", options.video_dir, "cannot make this folder");
  }
  if (options.scenarios.empty()) Fail("batch", "", "needs at least one scenario");
  if (options.out.empty()) Fail("--out", "", "is required");
}

/// Every (scenario, variant) loaded once, before anything runs: a bad file or key stops the
/// batch at once. [scenario][variant].
std::vector<std::vector<scenario::LoadedScenario>> LoadEveryVariant(
    const BatchOptions& options, const std::vector<std::vector<std::string>>& variants) {
  std::vector<std::vector<scenario::LoadedScenario>> loaded(options.scenarios.size());
  for (std::size_t s = 0; s < options.scenarios.size(); ++s) {
    for (const auto& variant : variants) {
      std::vector<scenario::Override> overrides;
      for (const std::string& text : variant) overrides.push_back({text});
      loaded[s].push_back(scenario::LoadScenario(options.scenarios[s], overrides));
    }
  }
  return loaded;
}

/// This shard's jobs not yet in the output file; counts the skipped ones.
std::vector<BatchJob> PendingJobs(const BatchOptions& options, BatchProgress& counts) {
  const std::set<std::string> done = ReadDone(options.out);
  std::vector<BatchJob> todo;
  for (BatchJob& job : PlanJobs(options)) {
    if (static_cast<int>(job.number % static_cast<std::size_t>(options.shards)) != options.shard) continue;
    if (done.count(job.key)) {
      ++counts.skipped;
      continue;
    }
    todo.push_back(std::move(job));
  }
  return todo;
}

/// The JSON Lines record of one finished job.
std::string RecordLine(const BatchJob& job, const EpisodeResult& r, const BatchOptions& options,
                       const std::vector<std::string>& variant_settings,
                       const scenario::Scenario& scenario) {
  nlohmann::json record = nlohmann::json::parse(EpisodeJson(r, -1));
  record["job"] = job.number;
  record["job_key"] = job.key;
  record["scenario_file"] = options.scenarios[job.scenario];
  nlohmann::json variant = nlohmann::json::object();
  for (const std::string& setting : variant_settings) {
    const std::size_t eq = setting.find('=');
    variant[setting.substr(0, eq)] = setting.substr(eq + 1);
  }
  record["variant"] = variant;
  record["t_star_s"] =
      TimeOptimal(r.shortest_path_m, scenario.robot.max_speed_mps, scenario.robot.max_accel_mps2);
  return record.dump(-1) + "\n";
}

/// One write of the whole line on an O_APPEND descriptor (a killed run leaves at most a
/// partial last line, which the next run cuts off); false with errno set when it fails.
bool AppendLine(int fd, const std::string& line) {
  std::size_t written = 0;
  while (written < line.size()) {
    const ssize_t n = ::write(fd, line.data() + written, line.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    written += static_cast<std::size_t>(n);
  }
  return true;
}

/// Failure videos, one after another (one GL context) and in job order.
void WriteFailureVideos(const BatchOptions& options, const std::vector<BatchJob>& todo,
                        std::vector<std::size_t> failures,
                        const std::vector<std::vector<std::string>>& variants,
                        const std::vector<std::vector<scenario::LoadedScenario>>& loaded) {
  std::sort(failures.begin(), failures.end());
  for (std::size_t k : failures) {
    const BatchJob& job = todo[k];
    const std::string name =
        FailureVideoName(options.scenarios[job.scenario], variants[job.variant], job.seed);
    WriteEpisodeVideo(loaded[job.scenario][job.variant], job.seed,
                      options.video_dir + "/" + name + ".mp4");
  }
}

}  // namespace

std::string FailureVideoName(const std::string& scenario_file,
                             const std::vector<std::string>& settings, std::uint64_t seed) {
  std::string name = std::filesystem::path(scenario_file).stem().string() + "_" +
                     (settings.empty() ? std::string("base") : Join(settings, "_")) + "_seed" +
                     std::to_string(seed);
  for (char& ch : name) {
    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '_' && ch != '-' && ch != '.')
      ch = '-';
  }
  return name;
}

std::string FailureVideoNameOfJob(const std::string& job_key) {
  const std::size_t first = job_key.find('|'), last = job_key.rfind('|');
  if (first == std::string::npos || last == first) return "";
  std::vector<std::string> settings;
  std::istringstream in(job_key.substr(first + 1, last - first - 1));
  for (std::string setting; std::getline(in, setting, ';');) {
    if (!setting.empty()) settings.push_back(setting);
  }
  const std::string seed = job_key.substr(last + 1);
  if (seed.empty() || seed.find_first_not_of("0123456789") != std::string::npos) return "";
  return FailureVideoName(job_key.substr(0, first), settings, std::stoull(seed));
}

BatchProgress RunBatch(const BatchOptions& options,
                       const std::function<void(const BatchProgress&)>& progress,
                       const std::function<bool()>& stop) {
  const auto stop_requested = [&stop] { return stop && stop(); };
  const auto started = std::chrono::steady_clock::now();
  CheckBatchOptions(options);
  const auto variants = JobSettings(options);
  const auto loaded = LoadEveryVariant(options, variants);
  // Locked before reading what is done: the partial last line a killed run left is cut under
  // the lock too.
  const int fd = OpenLocked(options.out);
  const ClosesFd closes{fd};
  BatchProgress counts;
  const std::vector<BatchJob> todo = PendingJobs(options, counts);
  counts.total = todo.size();
  std::mutex lock;
  std::vector<std::size_t> failures;  // indices into todo
  std::atomic<std::size_t> next{0};
  std::string error;
  bool internal_error = false;  // a failed NAVBED_CHECK or another bug, not bad input
  const auto work = [&] {
    for (std::size_t k; !stop_requested() && (k = next++) < todo.size();) {
      const BatchJob& job = todo[k];
      const scenario::LoadedScenario& scenario_file = loaded[job.scenario][job.variant];
      EpisodeResult r;
      try {
        r = RunEpisode(scenario_file, job.seed);
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> guard(lock);
        if (error.empty()) {
          error = job.key + ": " + e.what();
          internal_error = dynamic_cast<const InputError*>(&e) == nullptr;
        }
        next = todo.size();
        return;
      }
      const std::string line =
          RecordLine(job, r, options, variants[job.variant], scenario_file.scenario);
      std::lock_guard<std::mutex> guard(lock);
      if (!AppendLine(fd, line)) {
        if (error.empty()) error = options.out + ": cannot write: " + std::strerror(errno);
        next = todo.size();
        return;
      }
      ++counts.done;
      if (r.outcome != Outcome::kArrived || r.collisions > 0) {
        ++counts.failed;
        failures.push_back(k);
      }
      counts.elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      if (progress) progress(counts);
    }
  };
  const int threads = options.jobs > 0 ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (!error.empty() && internal_error) throw CheckError(error);  // exit 3: a bug, not the input
  if (!error.empty()) throw InputError(Problem{SourceLocation{"batch", 0, 0}, "", "", error});
  counts.interrupted = stop_requested() && counts.done < counts.total;
  if (!options.videos_of.empty() && !counts.interrupted)
    WriteFailureVideos(options, todo, failures, variants, loaded);
  return counts;
}

}  // namespace navbed::episode
