// Shared by tests that check a killed process is gone: no such process, or a
// zombie that only waits to be reaped by init (Linux: read from /proc).
#pragma once

#include <signal.h>
#include <sys/types.h>

#include <cerrno>
#include <chrono>
#include <fstream>
#include <string>
#include <thread>

namespace foon::test {

inline bool process_gone(pid_t pid) {
  if (::kill(pid, 0) != 0) return errno == ESRCH;
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return true;
  const std::size_t close = line.rfind(')');
  return close != std::string::npos && close + 2 < line.size() &&
         (line[close + 2] == 'Z' || line[close + 2] == 'X');
}

/// process_gone(pid) within a bound. A SIGKILL is delivered asynchronously:
/// the process may still be on its way out for a moment after the sender has
/// exited, more so on a loaded machine. The bound (10 s) is generous on
/// purpose: it is not a speed target, only "it does end".
inline bool process_gone_soon(pid_t pid) {
  constexpr int kPolls = 1000;
  for (int i = 0; i < kPolls; ++i) {
    if (process_gone(pid)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return process_gone(pid);
}

}  // namespace foon::test
