// The registry and the signal handler of foon/planning/termination_cleanup.hpp.
//
// Slots are lock-free: a process slot holds its pid (0 = free), a folder slot
// a state (free, being written, ready) published with release/acquire after
// its path is written. The handler only reads, and never returns, so an entry
// half-written by the interrupted code is just skipped.
#include "foon/planning/termination_cleanup.hpp"

#include <fcntl.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <cstdint>
#include <cstring>
#include <string>
#include <system_error>

namespace foon {
namespace {

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};
/// Deepest folder nesting removed by the handler (the planner's folders are flat).
constexpr int kMaxRemoveDepth = 16;
/// Sleep between looks at a worker that has not ended yet.
constexpr long kWorkerPollNanoseconds = 10'000'000;

std::atomic<pid_t> g_groups[kCleanupSlots];
std::atomic<pid_t> g_workers[kCleanupSlots];

enum DirectoryState : int { kFree = 0, kWriting = 1, kReady = 2 };
struct DirectorySlot {
  std::atomic<int> state{kFree};
  char path[PATH_MAX];
};
DirectorySlot g_directories[kCleanupSlots];

int add_pid(std::atomic<pid_t>* slots, pid_t pid) {
  if (pid <= 0) return -1;
  for (int i = 0; i < kCleanupSlots; ++i) {
    pid_t expected = 0;
    if (slots[i].compare_exchange_strong(expected, pid)) return i;
  }
  return -1;
}

void remove_pid(std::atomic<pid_t>* slots, int slot) {
  if (slot >= 0 && slot < kCleanupSlots) slots[slot].store(0);
}

// ---- what the handler calls: async-signal-safe only ------------------------

/// Linux's record of getdents64.
struct DirectoryEntry64 {
  std::uint64_t inode;
  std::int64_t offset;
  unsigned short length;
  unsigned char type;
  char name[1];
};

bool is_dot_or_dot_dot(const char* name) {
  return name[0] == '.' && (name[1] == '\0' || (name[1] == '.' && name[2] == '\0'));
}

/// Removes `name` (relative to `parent_fd`, or absolute) and, for a folder, its
/// contents; symbolic links are removed, never followed.
void remove_tree(int parent_fd, const char* name, int depth) {
  if (::unlinkat(parent_fd, name, 0) == 0 || errno == ENOENT) return;
  if (depth > kMaxRemoveDepth) return;
  const int fd = ::openat(parent_fd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) return;
  char buffer[4096];
  // Entries are removed while the folder is read: read it again from the
  // start until a pass finds nothing left to remove.
  for (bool removed_some = true; removed_some;) {
    removed_some = false;
    ::lseek(fd, 0, SEEK_SET);
    for (;;) {
      const long n = ::syscall(SYS_getdents64, fd, buffer, sizeof buffer);
      if (n <= 0) break;
      for (long offset = 0; offset < n;) {
        const auto* entry = reinterpret_cast<const DirectoryEntry64*>(buffer + offset);
        offset += entry->length;
        if (is_dot_or_dot_dot(entry->name)) continue;
        remove_tree(fd, entry->name, depth + 1);
        removed_some = true;
      }
    }
  }
  ::close(fd);
  ::unlinkat(parent_fd, name, AT_REMOVEDIR);
}

void sleep_a_little() {
  timespec pause{0, kWorkerPollNanoseconds};
  ::nanosleep(&pause, nullptr);
}

/// Waits for child `pid` up to `max_s` seconds; true when it was reaped.
bool reap_within(pid_t pid, double max_s) {
  const long rounds = static_cast<long>(max_s * 1e9 / static_cast<double>(kWorkerPollNanoseconds));
  for (long i = 0; i <= rounds; ++i) {
    const pid_t r = ::waitpid(pid, nullptr, WNOHANG);
    if (r == pid || (r < 0 && errno != EINTR)) return true;
    sleep_a_little();
  }
  return false;
}

void on_termination_signal(int sig) {
  // 1. Workers: SIGTERM, so that each cleans up its own planners and folders.
  for (auto& slot : g_workers) {
    const pid_t pid = slot.load();
    if (pid > 0) ::kill(pid, SIGTERM);
  }
  for (auto& slot : g_workers) {
    const pid_t pid = slot.load();
    if (pid > 0 && !reap_within(pid, kWorkerGraceSeconds)) {
      ::kill(pid, SIGKILL);
      reap_within(pid, 1.0);
    }
  }
  // 2. Planner process groups: SIGKILL to every member, then reap the leader.
  for (auto& slot : g_groups) {
    const pid_t pgid = slot.load();
    if (pgid > 0) ::kill(-pgid, SIGKILL);
  }
  for (auto& slot : g_groups) {
    const pid_t pgid = slot.load();
    if (pgid > 0) reap_within(pgid, 1.0);
  }
  // 3. Folders.
  for (auto& slot : g_directories) {
    if (slot.state.load(std::memory_order_acquire) == kReady) remove_tree(AT_FDCWD, slot.path, 0);
  }
  ::_exit(128 + sig);
}

sigset_t termination_signals() {
  sigset_t set;
  sigemptyset(&set);
  for (int sig : kSignals) sigaddset(&set, sig);
  return set;
}

}  // namespace

void install_termination_cleanup() {
  struct sigaction action {};
  action.sa_handler = on_termination_signal;
  action.sa_mask = termination_signals();  // one cleanup at a time
  action.sa_flags = SA_RESTART;
  for (int sig : kSignals) {
    struct sigaction old {};
    if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    ::sigaction(sig, &action, nullptr);
  }
}

TerminationSignalsBlocked::TerminationSignalsBlocked() {
  const sigset_t set = termination_signals();
  ::pthread_sigmask(SIG_BLOCK, &set, &previous_);
}

TerminationSignalsBlocked::~TerminationSignalsBlocked() {
  ::pthread_sigmask(SIG_SETMASK, &previous_, nullptr);
}

namespace cleanup {

int add_process_group(pid_t pgid) { return add_pid(g_groups, pgid); }
void remove_process_group(int slot) { remove_pid(g_groups, slot); }
int add_worker(pid_t pid) { return add_pid(g_workers, pid); }
void remove_worker(int slot) { remove_pid(g_workers, slot); }

int add_directory(const std::filesystem::path& dir) {
  std::error_code ec;
  const std::string path = std::filesystem::absolute(dir, ec).string();
  if (ec || path.size() >= PATH_MAX) return -1;
  for (int i = 0; i < kCleanupSlots; ++i) {
    int expected = kFree;
    if (!g_directories[i].state.compare_exchange_strong(expected, kWriting)) continue;
    std::memcpy(g_directories[i].path, path.c_str(), path.size() + 1);
    g_directories[i].state.store(kReady, std::memory_order_release);
    return i;
  }
  return -1;
}

void remove_directory(int slot) {
  if (slot >= 0 && slot < kCleanupSlots)
    g_directories[slot].state.store(kFree, std::memory_order_release);
}

}  // namespace cleanup
}  // namespace foon
