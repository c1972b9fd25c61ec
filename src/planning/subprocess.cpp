// posix_spawn with a captured log, a process-group timeout and no zombies.
//
// The child becomes the leader of a new process group before it execs
// (POSIX_SPAWN_SETPGROUP, so the group exists before the parent may signal it). Its
// stdout and stderr go to one pipe that the parent drains with poll(). The
// parent watches for the child's exit with waitid(WNOWAIT) (woken by a pidfd
// where Linux has one, else polling every 10 ms), which leaves the child a
// zombie: its pid, and so its process-group id, cannot be reused while
// the parent sends SIGKILL to the group to remove whatever the child left
// behind. Only then is the child reaped. From the spawn until then the child's
// group is in the termination-cleanup registry (termination_cleanup.hpp), so
// that a signal to this process kills it too; the spawn and the registration
// happen with the termination signals blocked.
#include "planning/subprocess.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "foon/error.hpp"
#include "foon/planning/termination_cleanup.hpp"

namespace foon::detail {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// Serializes the stack-limit change around a spawn (the limit is this
/// process's while the child is made; see spawn_child).
std::mutex& stack_limit_mutex() {
  static std::mutex m;
  return m;
}

/// Signals whose disposition the child gets reset to the default: SIG_IGN
/// survives exec, and a program such as the search must not start with them
/// ignored.
sigset_t signals_reset_in_child() {
  sigset_t set;
  sigemptyset(&set);
  for (int sig : {SIGPIPE, SIGTERM, SIGINT, SIGQUIT, SIGHUP, SIGCHLD, SIGALRM, SIGUSR1, SIGUSR2})
    sigaddset(&set, sig);
  return set;
}

/// posix_spawn's attributes and file actions, destroyed on every way out.
struct SpawnSetup {
  SpawnSetup() {
    attr_ok = ::posix_spawnattr_init(&attr) == 0;
    actions_ok = ::posix_spawn_file_actions_init(&actions) == 0;
  }
  ~SpawnSetup() {
    if (attr_ok) ::posix_spawnattr_destroy(&attr);
    if (actions_ok) ::posix_spawn_file_actions_destroy(&actions);
  }
  SpawnSetup(const SpawnSetup&) = delete;
  SpawnSetup& operator=(const SpawnSetup&) = delete;

  posix_spawnattr_t attr{};
  posix_spawn_file_actions_t actions{};
  bool attr_ok = false;
  bool actions_ok = false;
};

/// Starts argv[0] with posix_spawn (on glibc a vfork-like clone: the
/// parent's memory is neither copied nor write-protected, which fork would
/// do for the whole simulation): its own process group, no blocked signals,
/// the usual dispositions, stdin from `in_fd`, stdout and stderr to `out_fd`,
/// in `cwd` (null: ours). The stack limit is raised towards `stack_bytes` in
/// this process for the spawn and put back after it (the child keeps it).
/// Returns 0 and the pid, or the errno of the failed step and its name.
int spawn_child(char* const* argv, const char* cwd, int in_fd, int out_fd, std::size_t stack_bytes,
                pid_t& pid, const char*& failed_step) {
  SpawnSetup setup;
  failed_step = "spawn setup";
  if (!setup.attr_ok || !setup.actions_ok) return ENOMEM;
  const sigset_t defaults = signals_reset_in_child();
  sigset_t none;
  sigemptyset(&none);
  int rc = ::posix_spawnattr_setflags(
      &setup.attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);
  if (rc == 0) rc = ::posix_spawnattr_setpgroup(&setup.attr, 0);
  if (rc == 0) rc = ::posix_spawnattr_setsigmask(&setup.attr, &none);
  if (rc == 0) rc = ::posix_spawnattr_setsigdefault(&setup.attr, &defaults);
  if (rc == 0 && cwd != nullptr) rc = ::posix_spawn_file_actions_addchdir_np(&setup.actions, cwd);
  if (rc == 0) rc = ::posix_spawn_file_actions_adddup2(&setup.actions, in_fd, STDIN_FILENO);
  if (rc == 0) rc = ::posix_spawn_file_actions_adddup2(&setup.actions, out_fd, STDOUT_FILENO);
  if (rc == 0) rc = ::posix_spawn_file_actions_adddup2(&setup.actions, out_fd, STDERR_FILENO);
  if (rc != 0) return rc;

  std::lock_guard<std::mutex> lock(stack_limit_mutex());
  struct rlimit before {};
  bool restore = false;
  if (stack_bytes > 0 && ::getrlimit(RLIMIT_STACK, &before) == 0) {
    rlim_t wanted = static_cast<rlim_t>(stack_bytes);
    if (before.rlim_max != RLIM_INFINITY && wanted > before.rlim_max) wanted = before.rlim_max;
    if (before.rlim_cur != RLIM_INFINITY && wanted > before.rlim_cur) {
      struct rlimit raised = before;
      raised.rlim_cur = wanted;
      restore = ::setrlimit(RLIMIT_STACK, &raised) == 0;  // best effort: else the old limit
    }
  }
  failed_step = "exec";
  rc = ::posix_spawn(&pid, argv[0], &setup.actions, &setup.attr, argv, environ);
  if (restore) ::setrlimit(RLIMIT_STACK, &before);
  return rc;
}

class Fd {
 public:
  Fd() = default;
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() { reset(); }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  Fd(Fd&& other) noexcept : fd_(other.release()) {}
  Fd& operator=(Fd&& other) noexcept {
    if (this != &other) reset(other.release());
    return *this;
  }
  int release() {
    const int fd = fd_;
    fd_ = -1;
    return fd;
  }
  int get() const { return fd_; }
  bool open() const { return fd_ >= 0; }
  void reset(int fd = -1) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = fd;
  }

 private:
  int fd_ = -1;
};

/// The output collected so far, bounded by dropping from the front.
class OutputBuffer {
 public:
  explicit OutputBuffer(std::size_t limit) : limit_(std::max<std::size_t>(limit, 1024)) {}
  void append(const char* data, std::size_t n) {
    text_.append(data, n);
    if (text_.size() > limit_ + limit_ / 4) {
      const std::size_t drop = text_.size() - limit_;
      text_.erase(0, drop);
      dropped_ += drop;
    }
  }
  std::string take() {
    if (dropped_ == 0) return std::move(text_);
    return "[... " + std::to_string(dropped_) + " bytes of output dropped ...]\n" + text_;
  }

 private:
  std::size_t limit_;
  std::size_t dropped_ = 0;
  std::string text_;
};

/// Reads what is available (non-blocking fd); closes it at end of file.
void drain(Fd& fd, OutputBuffer& out) {
  char buf[16384];
  while (fd.open()) {
    const ssize_t n = ::read(fd.get(), buf, sizeof buf);
    if (n > 0) {
      out.append(buf, static_cast<std::size_t>(n));
    } else if (n == 0) {
      fd.reset();
    } else if (errno == EINTR) {
      continue;
    } else {
      if (errno != EAGAIN && errno != EWOULDBLOCK) fd.reset();
      return;
    }
  }
}

/// A file descriptor that becomes readable when process `pid` ends (Linux
/// pidfd_open, 5.3+); -1 where there is none (the exit is then polled for).
int open_pidfd(pid_t pid) {
#ifdef __NR_pidfd_open
  const long fd = ::syscall(__NR_pidfd_open, pid, 0);
  return fd >= 0 ? static_cast<int>(fd) : -1;
#else
  (void)pid;
  return -1;
#endif
}

/// What is left to write to the child's stdin socket (PendingSubprocess).
struct PendingInput {
  Fd fd;
  std::string data;
  std::size_t sent = 0;

  /// Writes what the socket takes now; closes it (end of file for the
  /// child) when all is written or the child cannot read any more.
  void send_some() {
    while (fd.open() && sent < data.size()) {
      const ssize_t n =
          ::send(fd.get(), data.data() + sent, data.size() - sent, MSG_NOSIGNAL | MSG_DONTWAIT);
      if (n > 0) {
        sent += static_cast<std::size_t>(n);
      } else if (n < 0 && errno == EINTR) {
        continue;
      } else {
        if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) return;
        fd.reset();  // the child closed its end (or ended): its exit will tell
      }
    }
    if (sent >= data.size()) fd.reset();
  }
};

/// Waits up to `max_wait_s` for output, for room to write `input` (may be
/// null) or for the child's exit. Returns true once the child has ended (it
/// is left a zombie, not reaped); `lost` is set when its state cannot be
/// queried at all.
bool wait_a_little(pid_t pid, const Fd& pidfd, Fd& out_fd, OutputBuffer& out, PendingInput* input,
                   double max_wait_s, bool& lost) {
  siginfo_t info{};
  for (;;) {
    info.si_pid = 0;
    if (::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0) {
      if (info.si_pid == pid) return true;
      break;
    }
    if (errno == EINTR) continue;
    lost = true;  // ECHILD: somebody else reaped it (SIGCHLD ignored)
    return true;
  }
  // With a pidfd the child's exit wakes the poll; without one, poll at most
  // 10 ms at a time and notice the exit with waitid.
  const double cap_ms = pidfd.open() ? 100.0 : 10.0;
  const int ms = static_cast<int>(std::clamp(max_wait_s * 1000.0, 0.0, cap_ms));
  pollfd p[3];
  nfds_t n = 0;
  int out_at = -1;
  int in_at = -1;
  if (out_fd.open()) {
    out_at = static_cast<int>(n);
    p[n++] = pollfd{out_fd.get(), POLLIN, 0};
  }
  if (input != nullptr && input->fd.open()) {
    in_at = static_cast<int>(n);
    p[n++] = pollfd{input->fd.get(), POLLOUT, 0};
  }
  if (pidfd.open()) p[n++] = pollfd{pidfd.get(), POLLIN, 0};
  const int rc = ::poll(p, n, ms);
  if (rc > 0 && out_at >= 0 && p[out_at].revents != 0) drain(out_fd, out);
  if (rc > 0 && in_at >= 0 && p[in_at].revents != 0) input->send_some();
  return false;
}

void kill_group(pid_t pgid, int sig) {
  if (pgid > 0) ::kill(-pgid, sig);
}

/// Whether a process of group `pgid` is still alive (zombies do not count: an
/// orphan killed with its group stays one until init reaps it). Linux: read
/// from /proc; elsewhere assumed not.
bool group_has_live_members(pid_t pgid) {
  if (::kill(-pgid, 0) != 0 && errno == ESRCH) return false;
  std::error_code ec;
  std::filesystem::directory_iterator it("/proc", ec);
  if (ec) return false;
  for (const auto& entry : it) {
    const std::string name = entry.path().filename().string();
    if (name.empty() ||
        !std::all_of(name.begin(), name.end(), [](char c) { return c >= '0' && c <= '9'; })) {
      continue;
    }
    std::ifstream stat(entry.path() / "stat");
    std::string line;
    if (!std::getline(stat, line)) continue;
    const std::size_t close = line.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream fields(line.substr(close + 1));
    char state = '?';
    long ppid = 0;
    long pgrp = 0;
    if (!(fields >> state >> ppid >> pgrp)) continue;
    if (pgrp == static_cast<long>(pgid) && state != 'Z' && state != 'X') return true;
  }
  return false;
}

/// Waits (up to `max_wait_s`) until SIGKILLed members of the group are dead.
void wait_for_group_to_die(pid_t pgid, double max_wait_s) {
  const auto start = Clock::now();
  while (group_has_live_members(pgid) && seconds_since(start) < max_wait_s) {
    ::usleep(2000);
  }
}

/// The forked child until reaped: SIGKILL to its group and waitpid on every
/// way out, exceptions included.
struct Child {
  Child(pid_t p, int registry_slot) : pid(p), slot(registry_slot) {}
  ~Child() { kill_and_reap(); }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  void kill_and_reap() {
    if (reaped) return;
    kill_group(pid, SIGKILL);
    cleanup::remove_process_group(slot);  // before the pid can be reused
    while (::waitpid(pid, &status, 0) < 0) {
      if (errno != EINTR) {
        lost = true;
        break;
      }
    }
    reaped = true;
  }

  pid_t pid;
  int slot;  ///< in the termination-cleanup registry
  int status = 0;
  bool reaped = false;
  bool lost = false;
};

/// result.end, exit_code and signal from how the child ended.
void set_how_it_ended(SubprocessResult& result, bool timed_out, bool lost, int wait_status) {
  if (timed_out) {
    result.end = SubprocessResult::End::TimedOut;
    if (!lost && WIFSIGNALED(wait_status)) result.signal = WTERMSIG(wait_status);
    if (!lost && WIFEXITED(wait_status)) result.exit_code = WEXITSTATUS(wait_status);
  } else if (lost) {
    result.end = SubprocessResult::End::StatusLost;
  } else if (WIFEXITED(wait_status)) {
    result.end = SubprocessResult::End::Exited;
    result.exit_code = WEXITSTATUS(wait_status);
  } else {
    result.end = SubprocessResult::End::Signaled;
    result.signal = WIFSIGNALED(wait_status) ? WTERMSIG(wait_status) : 0;
  }
}

/// A spawned child until its result is read: the pipes, the pidfd and the
/// child that is killed and reaped on every way out.
struct SpawnedChild {
  SubprocessResult result;  ///< SpawnFailed and why when there is no child
  std::unique_ptr<Child> child;
  Fd pidfd;
  Fd out_r;
  Fd in_w;  ///< the parent's end of the stdin socket (stdin_socket), else closed
};

/// Starts the request's program: stdin from request.stdin_path, or with
/// `stdin_socket` from a socket whose other end is `in_w`.
void spawn(const SubprocessRequest& request, bool stdin_socket, SpawnedChild& s) {
  if (request.argv.empty()) throw std::invalid_argument("run_subprocess: empty argv");
  const auto start = Clock::now();
  SubprocessResult& result = s.result;
  std::vector<std::string> args = request.argv;
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string cwd = request.working_directory.string();

  auto spawn_failed = [&](const char* step, int err) {
    result.end = SubprocessResult::End::SpawnFailed;
    result.error_step = step;
    result.error = err;
    result.wall_time_s = seconds_since(start);
  };

  // The working directory and stdin are checked here, so that a failure
  // names its step (posix_spawn reports only an errno).
  if (!cwd.empty()) {
    struct stat st {};
    if (::stat(cwd.c_str(), &st) != 0) return spawn_failed("chdir", errno);
    if (!S_ISDIR(st.st_mode)) return spawn_failed("chdir", ENOTDIR);
  }
  Fd in_fd;
  if (stdin_socket) {
    int sv[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0)
      return spawn_failed("socketpair", errno);
    in_fd.reset(sv[0]);
    s.in_w.reset(sv[1]);
    ::shutdown(sv[0], SHUT_WR);  // the child only reads
  } else {
    std::filesystem::path in_path =
        request.stdin_path.empty() ? std::filesystem::path("/dev/null") : request.stdin_path;
    if (in_path.is_relative() && !request.working_directory.empty())
      in_path = request.working_directory / in_path;
    in_fd.reset(::open(in_path.c_str(), O_RDONLY | O_CLOEXEC));
    if (!in_fd.open()) return spawn_failed("open stdin", errno);
  }

  int out_pipe[2];
  if (::pipe2(out_pipe, O_CLOEXEC) != 0) return spawn_failed("pipe", errno);
  s.out_r.reset(out_pipe[0]);
  Fd out_w(out_pipe[1]);

  pid_t pid = -1;
  int registry_slot = -1;
  {
    const TerminationSignalsBlocked blocked;  // the child starts with none blocked
    const char* step = "";
    const int err = spawn_child(argv.data(), cwd.empty() ? nullptr : cwd.c_str(), in_fd.get(),
                                out_w.get(), request.stack_bytes, pid, step);
    if (err != 0) return spawn_failed(step, err);
    registry_slot = cleanup::add_process_group(pid);
  }
  result.pid = static_cast<int>(pid);
  s.child = std::make_unique<Child>(pid, registry_slot);
  s.pidfd.reset(open_pidfd(pid));
  ::fcntl(s.out_r.get(), F_SETFL, ::fcntl(s.out_r.get(), F_GETFL) | O_NONBLOCK);
}

/// Waits for the spawned child within `limit_s` from `start` (writing
/// `input` to its stdin socket, if any), kills what is left of its group and
/// reaps it.
SubprocessResult wait_for(SpawnedChild& s, const SubprocessRequest& request, PendingInput* input,
                          Clock::time_point start, double limit_s) {
  SubprocessResult result = std::move(s.result);
  if (!s.child) return result;  // SpawnFailed, and why
  Child& child = *s.child;
  const pid_t pid = child.pid;
  if (input != nullptr) input->send_some();
  OutputBuffer output(request.max_output_bytes);
  bool ended = false;
  bool timed_out = false;
  while (!ended) {
    const double left = limit_s - seconds_since(start);
    if (left <= 0) {
      timed_out = true;
      break;
    }
    ended = wait_a_little(pid, s.pidfd, s.out_r, output, input, left, child.lost);
  }

  if (timed_out) {
    kill_group(pid, SIGTERM);
    const auto term_sent = Clock::now();
    while (!ended) {
      const double left = request.terminate_grace_s - seconds_since(term_sent);
      if (left <= 0) break;
      ended = wait_a_little(pid, s.pidfd, s.out_r, output, input, left, child.lost);
    }
  }
  // Whatever is left of the group (the child's leftovers, or the child itself
  // when it ignored SIGTERM) gets SIGKILL while the child's pid is still ours.
  child.kill_and_reap();
  wait_for_group_to_die(pid, 2.0);
  drain(s.out_r, output);
  s.out_r.reset();
  s.in_w.reset();
  if (input != nullptr) input->fd.reset();

  result.output = output.take();
  result.wall_time_s = seconds_since(start);
  set_how_it_ended(result, timed_out, child.lost, child.status);
  s.child.reset();
  return result;
}

}  // namespace

SubprocessResult run_subprocess(const SubprocessRequest& request) {
  const auto start = Clock::now();
  SpawnedChild s;
  spawn(request, false, s);
  SubprocessResult result = wait_for(s, request, nullptr, start, request.timeout_s);
  result.wall_time_s = seconds_since(start);
  return result;
}

struct PendingSubprocess::State {
  SubprocessRequest request;
  SpawnedChild spawned;
  bool finished = false;
};

PendingSubprocess::PendingSubprocess(SubprocessRequest request)
    : state_(std::make_unique<State>()) {
  state_->request = std::move(request);
  spawn(state_->request, true, state_->spawned);
}

PendingSubprocess::~PendingSubprocess() {
  if (!state_ || !state_->spawned.child) return;
  // As after a run: the group gets SIGKILL, the child is reaped, and what it
  // started is given a moment to die.
  const pid_t pid = state_->spawned.child->pid;
  state_->spawned.child->kill_and_reap();
  wait_for_group_to_die(pid, 2.0);
}

bool PendingSubprocess::started() const { return state_->spawned.child != nullptr; }

int PendingSubprocess::pid() const { return started() ? state_->spawned.child->pid : -1; }

bool PendingSubprocess::waiting() const {
  if (state_->finished || !started()) return false;
  siginfo_t info{};
  const pid_t pid = state_->spawned.child->pid;
  for (;;) {
    info.si_pid = 0;
    if (::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0)
      return info.si_pid != pid;
    if (errno != EINTR) return false;
  }
}

SubprocessResult PendingSubprocess::finish(std::string input, double timeout_s) {
  if (state_->finished) throw std::logic_error("PendingSubprocess::finish called twice");
  state_->finished = true;
  const auto start = Clock::now();
  PendingInput pending;
  pending.fd = std::move(state_->spawned.in_w);
  pending.data = std::move(input);
  SubprocessResult result = wait_for(state_->spawned, state_->request, &pending, start, timeout_s);
  result.wall_time_s = seconds_since(start);
  return result;
}

std::filesystem::path find_executable_in_path(const std::string& name) {
  if (name.empty()) return {};
  if (name.find('/') != std::string::npos) {
    return ::access(name.c_str(), X_OK) == 0 ? std::filesystem::path(name)
                                             : std::filesystem::path();
  }
  const char* env = std::getenv("PATH");
  const std::string path = (env != nullptr && *env != '\0') ? env : "/usr/bin:/bin";
  std::size_t pos = 0;
  while (pos <= path.size()) {
    std::size_t end = path.find(':', pos);
    if (end == std::string::npos) end = path.size();
    std::string dir = path.substr(pos, end - pos);
    if (dir.empty()) dir = ".";
    const std::filesystem::path candidate = std::filesystem::path(dir) / name;
    std::error_code ec;
    if (std::filesystem::is_regular_file(candidate, ec) && ::access(candidate.c_str(), X_OK) == 0) {
      return std::filesystem::absolute(candidate, ec);
    }
    pos = end + 1;
  }
  return {};
}

TemporaryDirectory::TemporaryDirectory(const std::string& prefix) {
  const char* env = std::getenv("TMPDIR");
  std::filesystem::path base = (env != nullptr && *env != '\0') ? env : "/tmp";
  std::error_code ec;
  base = std::filesystem::absolute(base, ec);
  std::string tmpl = (base / (prefix + "XXXXXX")).string();
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back('\0');
  if (::mkdtemp(buf.data()) == nullptr) {
    const int err = errno;
    throw IoError("cannot create a temporary directory in '" + base.string() +
                  "' (TMPDIR): " + std::strerror(err));
  }
  path_ = buf.data();
  registry_slot_ = cleanup::add_directory(path_);
}

TemporaryDirectory::~TemporaryDirectory() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
  cleanup::remove_directory(registry_slot_);
}

}  // namespace foon::detail
