#pragma once
/// `navbed batch SCENARIO... --seeds A-B [--jobs N] [--vary key=v1,v2]... [--set key=value]...
/// [--variant 'k1=v1;k2=v2']... [--shard K/N] [--videos-of failures --video-dir DIR]
/// --out FILE.jsonl` (episode/batch.hpp) with a progress display on stderr: a
/// bar on a terminal, a plain line every 10 s otherwise. `navbed report FILE.jsonl...
/// [--group-by KEY]... [--format md|csv|json] [--pair KEY=A,B] [--plots DIR]` (episode/report.hpp).

#include <string>
#include <vector>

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

struct ReportCliOptions {
  std::vector<std::string> files;
  std::vector<std::string> group_by;
  std::string format = "md";
  std::string pair;
  std::string plots_dir;
};

int RunReportCommand(const ReportCliOptions& options);

}  // namespace navbed::cli
