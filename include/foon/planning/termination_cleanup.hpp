// Cleaning up after SIGINT, SIGTERM or SIGHUP: the planner process groups,
// worker processes and temporary folders alive when the signal comes.
//
// The library keeps a registry of them as it goes: run_subprocess() (the
// planner calls) registers each child's process group from its fork until it
// is reaped, and the planner's temporary folders ("foon-fd-*") register
// themselves while they exist. A tool that wants them cleaned up on a signal
// calls install_termination_cleanup() once at start; its handler then
//   1. sends SIGTERM to every registered worker process and waits for it (at
//      most kWorkerGraceSeconds, then SIGKILL): workers clean up their own;
//   2. sends SIGKILL to every registered process group and reaps its leader;
//   3. removes every registered folder with its contents;
//   4. ends the process with _exit(128 + signal): 130 after SIGINT, 143
//      after SIGTERM, 129 after SIGHUP.
// The handler uses async-signal-safe calls only. A signal whose disposition
// was SIG_IGN when install_termination_cleanup() ran (nohup, a background job
// of a non-interactive shell) stays ignored. Without the call no handler is
// installed: a library user keeps its own.
//
// The registry holds kCleanupSlots entries of each kind; what does not fit is
// cleaned up as usual, but not on a signal. POSIX (Linux: getdents64).
#pragma once

#include <signal.h>
#include <sys/types.h>

#include <filesystem>

namespace foon {

/// Entries of each kind (process groups, workers, folders) the registry holds.
inline constexpr int kCleanupSlots = 64;
/// How long the handler waits for a worker after SIGTERM before SIGKILL.
inline constexpr double kWorkerGraceSeconds = 5.0;

/// Installs the handlers for SIGINT, SIGTERM and SIGHUP (see above).
void install_termination_cleanup();

/// Blocks SIGINT, SIGTERM and SIGHUP while alive, so that a child started and
/// registered in between cannot be missed by the handler.
class TerminationSignalsBlocked {
 public:
  TerminationSignalsBlocked();
  ~TerminationSignalsBlocked();
  TerminationSignalsBlocked(const TerminationSignalsBlocked&) = delete;
  TerminationSignalsBlocked& operator=(const TerminationSignalsBlocked&) = delete;

 private:
  sigset_t previous_;
};

/// The registry (see above). Each add_* returns a slot for the matching
/// remove_*, or -1 when the registry is full; remove_*(-1) does nothing.
namespace cleanup {

/// A process group to SIGKILL (its leader `pgid` is this process's child).
int add_process_group(pid_t pgid);
void remove_process_group(int slot);

/// A worker process (a child) to SIGTERM and wait for.
int add_worker(pid_t pid);
void remove_worker(int slot);

/// A folder to remove with its contents (made absolute here).
int add_directory(const std::filesystem::path& dir);
void remove_directory(int slot);

}  // namespace cleanup
}  // namespace foon
