#pragma once
/// `navbed batch SCENARIO... --seeds A-B [--jobs N] [--vary key=v1,v2]... [--set key=value]...
/// [--variant 'k1=v1;k2=v2']... [--shard K/N] [--videos-of failures --video-dir DIR]
/// --out FILE.jsonl` (episode/batch.hpp) with a progress display on stderr: a
/// bar on a terminal, a plain line every 10 s otherwise. `navbed report FILE.jsonl...
/// [--group-by KEY]... [--format md|csv|json] [--pair KEY=A,B] [--plots DIR]
/// [--duplicates error|first]` (episode/report.hpp).

#include <string>
#include <vector>

#include "episode/report.hpp"

namespace navbed::cli {

struct BatchCliOptions {
  std::vector<std::string> scenarios;
  std::string seeds = "1-10";
  int jobs = 0;
  std::vector<std::string> vary, variants, overrides;
  std::string shard = "0/1";
  std::string out;
  std::string videos_of, video_dir;
};

int RunBatchCommand(const BatchCliOptions& options);

int RunReportCommand(const episode::ReportOptions& options);

}  // namespace navbed::cli
