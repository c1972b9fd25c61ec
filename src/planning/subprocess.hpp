// Private helper of the planning layer: running a program as a child process
// with its output captured, a wall-clock limit enforced on its whole process
// group, and a private temporary directory. POSIX only.
#pragma once

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace foon::detail {

struct SubprocessRequest {
  /// argv[0] is the path of the program, used as is (no PATH search; see
  /// find_executable_in_path). Must not be empty.
  std::vector<std::string> argv;
  /// Working directory of the child; empty = the caller's.
  std::filesystem::path working_directory;
  /// File the child reads as stdin (relative paths: from working_directory);
  /// empty = /dev/null. A file that cannot be opened is SpawnFailed ("open stdin").
  std::filesystem::path stdin_path;
  /// Wall-clock limit in seconds, measured from the spawn (> 0).
  double timeout_s = 60.0;
  /// After the limit: SIGTERM to the group, this long to exit, then SIGKILL.
  double terminate_grace_s = 1.0;
  /// Output beyond this is dropped from the front (the end of a log matters most).
  std::size_t max_output_bytes = std::size_t{64} << 20;
  /// The child's stack limit (RLIMIT_STACK soft limit) in bytes, raised to at
  /// most the hard limit and never lowered; 0 = inherited unchanged.
  std::size_t stack_bytes = 0;
};

struct SubprocessResult {
  enum class End {
    Exited,       ///< exited by itself; exit_code is set
    Signaled,     ///< killed by a signal it did not get from us; signal is set
    TimedOut,     ///< the limit was reached and the group was killed
    SpawnFailed,  ///< the program could not be started; error and error_step say why
    StatusLost,   ///< the child ended but its status could not be read (SIGCHLD ignored?)
  };
  End end = End::SpawnFailed;
  int exit_code = -1;
  int signal = 0;
  int error = 0;           ///< errno of the failed step (SpawnFailed)
  std::string error_step;  ///< "pipe", "fork", "chdir", "exec", ...
  std::string output;      ///< stdout and stderr, interleaved as written
  double wall_time_s = 0.0;
  int pid = -1;  ///< pid (and process group id) of the child
};

/// Runs the program and always reaps it; on return no process of its process
/// group is left running (everything in it got SIGKILL once the child ended).
/// While it runs, its group is in the termination-cleanup registry.
/// Throws only on misuse (empty argv) and std::bad_alloc.
SubprocessResult run_subprocess(const SubprocessRequest& request);

/// A program started before its input is ready, so that its start-up
/// (loading, static set-up) overlaps other work: spawned as run_subprocess
/// does, but reading stdin from a socket (request.stdin_path is ignored) that
/// finish() writes. The destructor kills its group and reaps it when
/// finish() was not called. The environment and working directory are the
/// ones at construction.
class PendingSubprocess {
 public:
  explicit PendingSubprocess(SubprocessRequest request);
  ~PendingSubprocess();
  PendingSubprocess(const PendingSubprocess&) = delete;
  PendingSubprocess& operator=(const PendingSubprocess&) = delete;

  /// Whether the program was started (else finish() returns SpawnFailed).
  bool started() const;
  /// Started, not finished, and still running (waiting for its input).
  bool waiting() const;
  /// The child's pid (and process group), -1 when it was not started.
  int pid() const;
  /// Writes `input` to its stdin, then end of file, and returns as
  /// run_subprocess does, the time limit `timeout_s` counted from this call.
  /// Once only (std::logic_error after that).
  SubprocessResult finish(std::string input, double timeout_s);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

/// The first executable `name` in $PATH (default "/usr/bin:/bin"); empty when none.
std::filesystem::path find_executable_in_path(const std::string& name);

/// A directory made with mkdtemp under $TMPDIR (else /tmp), removed with its
/// contents by the destructor, or by the termination cleanup on a signal
/// (foon/planning/termination_cleanup.hpp). Throws foon::IoError when it cannot be made.
class TemporaryDirectory {
 public:
  explicit TemporaryDirectory(const std::string& prefix);
  ~TemporaryDirectory();
  TemporaryDirectory(const TemporaryDirectory&) = delete;
  TemporaryDirectory& operator=(const TemporaryDirectory&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  int registry_slot_ = -1;  ///< in the termination-cleanup registry
};

}  // namespace foon::detail
