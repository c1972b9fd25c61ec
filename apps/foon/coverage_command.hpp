// `foon coverage FILE... [--json] [--seeds N] [--seed S] [--no-exec] [--timeout T]
// [--data-root DIR]`: how far libfoon gets with each FOON file, per file and
// in total:
//   units       functional units read (irregular lines normalized, malformed
//               units left out, as every foon command reads);
//   vocabulary  units whose motion is in data/vocabulary/motions.yaml, and the
//               motions that are not (with the line of their first unit);
//   catalogue   the types of the scene made for the file (read as a cook) by
//               how data/objects.yaml knows them (exact, class rule, none) and
//               the objects left without a cell;
//   macro       macro-solvable with Fast Downward or not, the kitchen-reading
//               rules applied, and without a plan the first unit (FILE:LINE)
//               whose inputs are not there (the reading flags of `foon plan`,
//               --literal and --no-*, apply to this column);
//   symbolic    when every motion is in the vocabulary and the macro level
//               plans: `foon_exec --recipe FILE --symbolic` in the scene made
//               for it, over N seeds from S (default 10 from 1): the trials
//               that succeed and the first failure; otherwise why not run.
// Text: one tab-separated line per file and a totals line; --json: one object
// per file under "files" and "totals". Exit 0 (coverage is a report, not a
// test); 2 for bad input (an unreadable file), 3 when the planner is missing.
#pragma once

#include <CLI/CLI.hpp>

#include "plan_reading.hpp"

#include <string>
#include <vector>

namespace foon_cli {

class CoverageCommand {
 public:
  /// Adds the `coverage` subcommand to `app`.
  explicit CoverageCommand(CLI::App& app);
  bool parsed() const { return command_->parsed(); }
  /// Runs the parsed command; the exit code.
  int run() const;

 private:
  CLI::App* command_ = nullptr;
  std::vector<std::string> files_;
  bool as_json_ = false;
  std::string seeds_ = "10";
  std::string seed_ = "1";
  bool no_exec_ = false;
  std::string timeout_ = "30";
  std::string data_root_;
  ReadingArgs reading_;
};

}  // namespace foon_cli
