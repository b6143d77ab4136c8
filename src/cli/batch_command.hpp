#pragma once
/// `navbed batch SCENARIO... --seeds A-B [--jobs N] [--vary key=v1,v2]... [--set key=value]...
/// [--shard K/N] --out FILE.jsonl` (episode/batch.hpp) with a progress display on stderr: a
/// bar on a terminal, a plain line every 10 s otherwise. `navbed report FILE.jsonl...
/// [--group-by KEY]... [--format md|csv|json] [--pair KEY=A,B]` (episode/report.hpp).

#include <string>
#include <vector>

namespace navbed::cli {

struct BatchCliOptions {
  std::vector<std::string> scenarios;
  std::string seeds = "1-10";
  int jobs = 0;
  std::vector<std::string> vary, overrides;
  std::string shard = "0/1";
  std::string out;
};

int RunBatchCommand(const BatchCliOptions& options);

struct ReportCliOptions {
  std::vector<std::string> files;
  std::vector<std::string> group_by;
  std::string format = "md";
  std::string pair;
};

int RunReportCommand(const ReportCliOptions& options);

}  // namespace navbed::cli
