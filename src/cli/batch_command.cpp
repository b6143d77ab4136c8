#include "cli/batch_command.hpp"

#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "cli/interrupt.hpp"
#include "episode/batch.hpp"
#include "episode/report.hpp"

namespace navbed::cli {

int RunBatchCommand(const BatchCliOptions& options) {
  episode::BatchOptions batch;
  batch.scenarios = options.scenarios;
  std::tie(batch.first_seed, batch.last_seed) = episode::ParseSeedRange(options.seeds);
  std::tie(batch.shard, batch.shards) = episode::ParseShard(options.shard);
  batch.jobs = options.jobs;
  batch.vary = options.vary;
  batch.variants = options.variants;
  batch.overrides = options.overrides;
  batch.out = options.out;
  batch.videos_of = options.videos_of;
  batch.video_dir = options.video_dir;
  const bool terminal = ::isatty(STDERR_FILENO) != 0;
  double last_line_s = 0.0;
  const auto show = [&](const episode::BatchProgress& p) {
    const double rate = p.elapsed_s > 0 ? p.done / p.elapsed_s : 0.0;
    const double eta = rate > 0 ? (p.total - p.done) / rate : 0.0;
    if (terminal) {
      const int width = 30, filled = p.total ? static_cast<int>(width * p.done / p.total) : width;
      std::fprintf(stderr, "\r[%s%s] %zu/%zu  %.1f episodes/s  ETA %.0f s  failures %zu ",
                   std::string(static_cast<std::size_t>(filled), '#').c_str(),
                   std::string(static_cast<std::size_t>(width - filled), '.').c_str(), p.done, p.total, rate, eta, p.failed);
    } else if (p.elapsed_s - last_line_s >= 10.0 || p.done == p.total) {
      last_line_s = p.elapsed_s;
      std::fprintf(stderr, "batch: %zu/%zu done, %.1f episodes/s, ETA %.0f s, %zu failures\n", p.done, p.total, rate, eta, p.failed);
    }
  };
  // Ctrl-C (or SIGTERM) stops taking new jobs; the running ones finish and are written.
  CatchInterrupts();
  const episode::BatchProgress end = episode::RunBatch(batch, show, Interrupted);
  if (terminal) std::fprintf(stderr, "\n");
  if (end.interrupted) {
    std::fprintf(stderr, "batch: interrupted after %zu of %zu episodes; every finished one is in %s; run the same "
                 "command again to resume\n", end.done, end.total, options.out.c_str());
    return kExitInterrupted;
  }
  std::fprintf(stderr, "batch: %zu episodes run, %zu already in %s, %zu did not arrive collision-free, %.1f s\n",
               end.done, end.skipped, options.out.c_str(), end.failed, end.elapsed_s);
  return 0;
}

int RunReportCommand(const episode::ReportOptions& options) {
  std::cout << episode::Report(options);
  return 0;
}

}  // namespace navbed::cli
