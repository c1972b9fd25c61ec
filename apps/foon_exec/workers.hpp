// foon_exec --jobs: runs worker processes (the foon_exec binary itself, one
// per trial), at most N at a time, each with its stdout and stderr in files.
//
// Header-only for the same reason as report.hpp. POSIX (posix_spawn, waitpid).
#pragma once

#include <errno.h>
#include <fcntl.h>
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
    return "crashed (signal " + std::to_string(signal) + (name ? std::string(", ") + name : "") + ")";
  }
};

/// A temporary directory, removed (with its contents) when this goes away.
class TempDirectory {
 public:
  TempDirectory() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "foon_exec.XXXXXX").string();
    std::vector<char> buf(tmpl.begin(), tmpl.end());
    buf.push_back('\0');
    if (!::mkdtemp(buf.data()))
      throw foon::IoError("cannot create a temporary directory " + tmpl + ": " + std::strerror(errno));
    path_ = buf.data();
  }
  ~TempDirectory() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDirectory(const TempDirectory&) = delete;
  TempDirectory& operator=(const TempDirectory&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// The environment of this process with `name` set to `value`.
inline std::vector<std::string> environment_with(const std::string& name, const std::string& value) {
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
                                              const std::vector<std::string>& environment, int parallel,
                                              const WorkerEvent& on_event = {}) {
  std::vector<WorkerOutcome> outcomes(jobs.size());
  std::vector<char*> envp;
  for (const std::string& e : environment) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);
  std::map<pid_t, std::size_t> running;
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
      pid_t pid = 0;
      const int rc = ::posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), envp.data());
      posix_spawn_file_actions_destroy(&actions);
      if (rc != 0) {
        spawn_error = "cannot run " + job.argv[0] + ": " + std::strerror(rc);
        stop = true;
        break;
      }
      outcomes[next].started = true;
      running.emplace(pid, next);
      if (on_event) on_event(next, false);
      ++next;
    }
    if (running.empty()) break;
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, 0);
    if (pid < 0) {
      if (errno == EINTR) continue;
      throw foon::IoError(std::string("waitpid: ") + std::strerror(errno));
    }
    const auto it = running.find(pid);
    if (it == running.end()) continue;  // not one of ours
    const std::size_t index = it->second;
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
