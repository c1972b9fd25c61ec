// foon_exec --jobs: runs worker processes (the foon_exec binary itself, one
// per trial), at most N at a time, each with its stdout and stderr in files.
//
// On SIGINT/SIGTERM (foon/planning/termination_cleanup.hpp) the running
// workers get SIGTERM and are waited for, and the temporary folder is removed:
// workers are registered from their spawn until they are reaped.
//
// Header-only for the same reason as report.hpp. POSIX (posix_spawn, waitid).
#pragma once

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <stdlib.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <system_error>
#include <vector>

#include "foon/error.hpp"
#include "foon/planning/termination_cleanup.hpp"

extern char** environ;

namespace foon_exec {

struct WorkerJob {
  std::vector<std::string> argv;  ///< argv[0] is the program run
  std::filesystem::path stdout_file;
  std::filesystem::path stderr_file;
};

struct WorkerOutcome {
  bool started = false;
  bool exited = false;  ///< exited normally, with exit_code
  int exit_code = -1;
  int signal = 0;  ///< when killed by a signal
  bool ok() const { return exited && (exit_code == 0 || exit_code == 1); }
  std::string describe() const {
    if (!started) return "was not started";
    if (exited) return "exited with code " + std::to_string(exit_code);
    const char* name = ::strsignal(signal);
    return "crashed (signal " + std::to_string(signal) + (name ? std::string(", ") + name : "") +
           ")";
  }
};

/// A temporary directory, removed (with its contents) when this goes away or on
/// a termination signal.
class TempDirectory {
 public:
  TempDirectory() {
    std::string tmpl =
        (std::filesystem::absolute(std::filesystem::temp_directory_path()) / "foon_exec.XXXXXX")
            .string();
    std::vector<char> buf(tmpl.begin(), tmpl.end());
    buf.push_back('\0');
    if (!::mkdtemp(buf.data()))
      throw foon::IoError("cannot create a temporary directory " + tmpl + ": " +
                          std::strerror(errno));
    path_ = buf.data();
    registry_slot_ = foon::cleanup::add_directory(path_);
  }
  ~TempDirectory() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
    foon::cleanup::remove_directory(registry_slot_);
  }
  TempDirectory(const TempDirectory&) = delete;
  TempDirectory& operator=(const TempDirectory&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  int registry_slot_ = -1;
};

/// The environment of this process with `name` set to `value`.
inline std::vector<std::string> environment_with(const std::string& name,
                                                 const std::string& value) {
  std::vector<std::string> env;
  const std::string prefix = name + "=";
  for (char** e = environ; e && *e; ++e)
    if (std::string(*e).rfind(prefix, 0) != 0) env.emplace_back(*e);
  env.push_back(prefix + value);
  return env;
}

/// Told when job `job` (an index into the list) has started (finished = false)
/// or ended (finished = true); for progress displays.
using WorkerEvent = std::function<void(std::size_t job, bool finished)>;

/// Runs every job, at most `parallel` at a time, in order of the list. After a
/// job that did not exit with 0 or 1 no further job is started (the running
/// ones are waited for). Returns one outcome per job.
inline std::vector<WorkerOutcome> run_workers(const std::vector<WorkerJob>& jobs,
                                              const std::vector<std::string>& environment,
                                              int parallel, const WorkerEvent& on_event = {}) {
  std::vector<WorkerOutcome> outcomes(jobs.size());
  std::vector<char*> envp;
  for (const std::string& e : environment) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);
  std::map<pid_t, std::pair<std::size_t, int>> running;  // pid -> job, registry slot
  std::size_t next = 0;
  bool stop = false;
  std::string spawn_error;
  while ((!stop && next < jobs.size()) || !running.empty()) {
    while (!stop && next < jobs.size() && static_cast<int>(running.size()) < parallel) {
      const WorkerJob& job = jobs[next];
      std::vector<char*> argv;
      for (const std::string& a : job.argv) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      posix_spawn_file_actions_t actions;
      posix_spawn_file_actions_init(&actions);
      posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
      posix_spawn_file_actions_addopen(&actions, 1, job.stdout_file.c_str(),
                                       O_WRONLY | O_CREAT | O_TRUNC, 0644);
      posix_spawn_file_actions_addopen(&actions, 2, job.stderr_file.c_str(),
                                       O_WRONLY | O_CREAT | O_TRUNC, 0644);
      // The worker starts with the default dispositions and no signal blocked.
      posix_spawnattr_t attributes;
      posix_spawnattr_init(&attributes);
      sigset_t none, defaults;
      sigemptyset(&none);
      sigemptyset(&defaults);
      for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&defaults, sig);
      posix_spawnattr_setsigmask(&attributes, &none);
      posix_spawnattr_setsigdefault(&attributes, &defaults);
      posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
      pid_t pid = 0;
      int rc = 0;
      int slot = -1;
      {
        const foon::TerminationSignalsBlocked blocked;  // spawned and registered, or neither
        rc = ::posix_spawn(&pid, argv[0], &actions, &attributes, argv.data(), envp.data());
        if (rc == 0) slot = foon::cleanup::add_worker(pid);
      }
      posix_spawnattr_destroy(&attributes);
      posix_spawn_file_actions_destroy(&actions);
      if (rc != 0) {
        spawn_error = "cannot run " + job.argv[0] + ": " + std::strerror(rc);
        stop = true;
        break;
      }
      outcomes[next].started = true;
      running.emplace(pid, std::make_pair(next, slot));
      if (on_event) on_event(next, false);
      ++next;
    }
    if (running.empty()) break;
    // Which child ended, left a zombie (WNOWAIT) so that its pid is not reused
    // before it leaves the registry; then reaped.
    siginfo_t info{};
    if (::waitid(P_ALL, 0, &info, WEXITED | WNOWAIT) != 0) {
      if (errno == EINTR) continue;
      throw foon::IoError(std::string("waitid: ") + std::strerror(errno));
    }
    const pid_t pid = info.si_pid;
    const auto it = running.find(pid);
    if (it != running.end()) foon::cleanup::remove_worker(it->second.second);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (it == running.end()) continue;  // not one of ours
    const std::size_t index = it->second.first;
    WorkerOutcome& outcome = outcomes[index];
    running.erase(it);
    if (WIFEXITED(status)) {
      outcome.exited = true;
      outcome.exit_code = WEXITSTATUS(status);
    } else if (WIFSIGNALED(status)) {
      outcome.signal = WTERMSIG(status);
    }
    if (on_event) on_event(index, true);
    if (!outcome.ok()) stop = true;
  }
  if (!spawn_error.empty()) throw foon::IoError(spawn_error);
  return outcomes;
}

}  // namespace foon_exec
