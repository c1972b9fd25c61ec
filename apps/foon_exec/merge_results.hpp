// foon_exec merge-results A.json B.json ... [--json OUT]
//
// Puts together the --json reports of runs of the same recipe, mode (symbolic
// or bullet) and partial setting, e.g. the shards of one run (--shard I/N):
// the trials sorted by seed (a seed in two files is an error), written as one
// report (report.hpp) to OUT (atomically) or, without --json, to stdout; the
// summary table goes to stdout, or to stderr when the JSON goes to stdout.
// When the inputs agree on "seed" and "trials_requested", the report keeps
// them and a warning names the seeds no file holds.
//
// Returns 0 when every merged trial succeeded, 1 when some failed, 2 for bad
// input (a file that is not such a report, or does not match the first; the
// message names the file and what was expected), 3 when a file cannot be read
// or written.
#pragma once

#include <string>
#include <vector>

namespace foon_exec {

int run_merge_results(const std::vector<std::string>& files, const std::string& json_out);

}  // namespace foon_exec
