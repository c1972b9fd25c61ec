// Runs a job in a child process with a bounded address space and CPU time:
// for tests that a computation fits in a generous budget (a quadratic one
// would not). A bound, not a measurement: nothing asserts how long it took.
// The budget is added to what the process has mapped already, so the bound
// means the same under sanitizers (which map large shadow regions up front).
#pragma once

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>

namespace foon::test {

/// Bytes of address space the process has mapped now (/proc/self/statm); 0 if unknown.
inline rlim_t mapped_bytes() {
  std::ifstream statm("/proc/self/statm");
  unsigned long long pages = 0;
  if (!(statm >> pages)) return 0;
  return static_cast<rlim_t>(pages) * static_cast<rlim_t>(::sysconf(_SC_PAGESIZE));
}

/// Bounds of the child; 0 = none.
struct ChildLimits {
  rlim_t memory_budget_bytes = 0;  ///< address space beyond what the parent has mapped
  rlim_t cpu_seconds = 0;          ///< CPU time (past it the child dies of SIGXCPU)
};

/// Exit code of a child that runs `job` within `limits`: 0 when job()
/// returned true, 1 when false, 2 when it threw (std::bad_alloc: the memory
/// budget ran out), 3 when a limit could not be set; 128 + signal when it died
/// of one (128 + SIGXCPU: out of CPU time); -1 when fork or waitpid failed.
template <typename Job>
int exit_code_in_limited_child(const ChildLimits& limits, const Job& job) {
  const rlim_t address_space =
      limits.memory_budget_bytes > 0 ? mapped_bytes() + limits.memory_budget_bytes : 0;
  std::fflush(nullptr);
  const pid_t child = ::fork();
  if (child < 0) return -1;
  if (child == 0) {
    if (address_space > 0) {
      const rlimit limit{address_space, address_space};
      if (::setrlimit(RLIMIT_AS, &limit) != 0) ::_exit(3);
    }
    if (limits.cpu_seconds > 0) {
      const rlimit limit{limits.cpu_seconds, limits.cpu_seconds};
      if (::setrlimit(RLIMIT_CPU, &limit) != 0) ::_exit(3);
    }
    try {
      ::_exit(job() ? 0 : 1);
    } catch (...) {
      ::_exit(2);
    }
  }
  int status = 0;
  if (::waitpid(child, &status, 0) != child) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace foon::test
