// Private helper of FastDownwardPlanner's sas backend: the search process
// started ahead of the next call (FastDownwardOptions::start_search_ahead).
//
// A spare is `downward` with its search arguments, started in its own
// private directory and waiting for the task on stdin; its start-up (about
// 4 ms of loading and set-up in up-fast-downward 1.0.0, more than the
// search of a micro task) then overlaps what the caller does between calls.
// A spare is only given to a call that would have started the same program
// with the same arguments in the same environment; any other is stopped and
// dropped. Thread-safe; the destructor stops a spare still waiting.
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "planning/subprocess.hpp"

namespace foon::detail {

struct SpareSearch {
  std::unique_ptr<TemporaryDirectory> directory;  ///< its working directory, sas_plan goes here
  std::vector<std::string> argv;
  std::vector<std::string> environment;        ///< this process's at the start
  std::unique_ptr<PendingSubprocess> process;  ///< declared last: stopped before the folder goes
};

class SearchAhead {
 public:
  /// The spare, when it runs `argv` in the present environment and still
  /// waits; none otherwise (and a spare that does not fit is stopped).
  std::unique_ptr<SpareSearch> take(const std::vector<std::string>& argv);
  /// Starts a spare for `request` (its working directory a new private
  /// one), replacing any; does nothing when it cannot be started.
  void start(SubprocessRequest request);
  /// Stops the spare, if any.
  void stop();

 private:
  std::mutex mutex_;
  std::unique_ptr<SpareSearch> spare_;
};

}  // namespace foon::detail
