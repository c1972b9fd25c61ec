// fork/exec with a captured log, a process-group timeout and no zombies.
//
// The child becomes the leader of a new process group (setpgid in both parent
// and child, so that the group exists before the parent may signal it). Its
// stdout and stderr go to one pipe that the parent drains with poll(). The
// parent watches for the child's exit with waitid(WNOWAIT) (woken by a pidfd
// where Linux has one, else polling every 10 ms), which leaves the child a
// zombie: its pid, and so its process-group id, cannot be reused while
// the parent sends SIGKILL to the group to remove whatever the child left
// behind. Only then is the child reaped. From the fork until then the child's
// group is in the termination-cleanup registry (termination_cleanup.hpp), so
// that a signal to this process kills it too; the fork and the registration
// happen with the termination signals blocked.
#include "planning/subprocess.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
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

/// Error codes the child reports through the exec-status pipe before _exit.
enum ChildStep : std::int32_t { kStepChdir = 1, kStepStdin = 2, kStepDup = 3, kStepExec = 4 };

const char* step_name(std::int32_t step) {
  switch (step) {
    case kStepChdir:
      return "chdir";
    case kStepStdin:
      return "open stdin";
    case kStepDup:
      return "dup2";
    case kStepExec:
      return "exec";
    default:
      return "start";
  }
}

/// Runs in the forked child: async-signal-safe calls only, never returns.
[[noreturn]] void child_main(char* const* argv, const char* cwd, const char* stdin_path, int out_fd,
                             int status_fd, std::size_t stack_bytes) {
  auto fail = [status_fd](std::int32_t step) {
    const std::int32_t msg[2] = {step, static_cast<std::int32_t>(errno)};
    ssize_t ignored = ::write(status_fd, msg, sizeof msg);
    (void)ignored;
    ::_exit(127);
  };
  ::setpgid(0, 0);
  // Dispositions set to SIG_IGN and the signal mask survive exec: undo them.
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  for (int sig : {SIGPIPE, SIGTERM, SIGINT, SIGQUIT, SIGHUP, SIGCHLD, SIGALRM, SIGUSR1, SIGUSR2}) {
    ::sigaction(sig, &dfl, nullptr);
  }
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);

  if (stack_bytes > 0) {  // raise the soft limit towards the request, within the hard limit
    struct rlimit stack {};
    if (::getrlimit(RLIMIT_STACK, &stack) == 0) {
      rlim_t wanted = static_cast<rlim_t>(stack_bytes);
      if (stack.rlim_max != RLIM_INFINITY && wanted > stack.rlim_max) wanted = stack.rlim_max;
      if (stack.rlim_cur != RLIM_INFINITY && wanted > stack.rlim_cur) {
        stack.rlim_cur = wanted;
        ::setrlimit(RLIMIT_STACK, &stack);  // best effort: the old limit stays on failure
      }
    }
  }
  if (cwd != nullptr && ::chdir(cwd) != 0) fail(kStepChdir);
  const int in_fd = ::open(stdin_path, O_RDONLY);
  if (in_fd < 0) fail(kStepStdin);
  if (::dup2(in_fd, STDIN_FILENO) < 0) fail(kStepDup);
  if (::dup2(out_fd, STDOUT_FILENO) < 0 || ::dup2(out_fd, STDERR_FILENO) < 0) fail(kStepDup);
  if (in_fd > STDERR_FILENO) ::close(in_fd);
  if (out_fd > STDERR_FILENO) ::close(out_fd);
  ::execv(argv[0], argv);
  fail(kStepExec);
  ::_exit(127);  // not reached
}

class Fd {
 public:
  Fd() = default;
  explicit Fd(int fd) : fd_(fd) {}
  ~Fd() { reset(); }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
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

/// Waits up to `max_wait_s` for output or for the child's exit. Returns true
/// once the child has ended (it is left a zombie, not reaped); `lost` is set
/// when its state cannot be queried at all.
bool wait_a_little(pid_t pid, const Fd& pidfd, Fd& out_fd, OutputBuffer& out, double max_wait_s,
                   bool& lost) {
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
  pollfd p[2];
  nfds_t n = 0;
  if (out_fd.open()) p[n++] = pollfd{out_fd.get(), POLLIN, 0};
  if (pidfd.open()) p[n++] = pollfd{pidfd.get(), POLLIN, 0};
  const int rc = ::poll(p, n, ms);
  if (rc > 0 && out_fd.open() && p[0].revents != 0) drain(out_fd, out);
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

/// Reads the child's status pipe until end of file, which comes at exec
/// (close-on-exec) or after the child wrote why it could not get there: true
/// and `msg` (step, errno) in that case.
bool read_exec_failure(const Fd& status_r, std::int32_t (&msg)[2]) {
  std::size_t got = 0;
  while (got < sizeof msg) {
    const ssize_t n = ::read(status_r.get(), reinterpret_cast<char*>(msg) + got, sizeof msg - got);
    if (n > 0) {
      got += static_cast<std::size_t>(n);
    } else if (n == 0 || errno != EINTR) {
      break;
    }
  }
  return got == sizeof msg;
}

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

}  // namespace

SubprocessResult run_subprocess(const SubprocessRequest& request) {
  if (request.argv.empty()) throw std::invalid_argument("run_subprocess: empty argv");
  const auto start = Clock::now();
  SubprocessResult result;

  std::vector<std::string> args = request.argv;
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string cwd = request.working_directory.string();
  const std::string stdin_path =
      request.stdin_path.empty() ? "/dev/null" : request.stdin_path.string();

  auto spawn_failed = [&](const char* step, int err) {
    result.end = SubprocessResult::End::SpawnFailed;
    result.error_step = step;
    result.error = err;
    result.wall_time_s = seconds_since(start);
    return result;
  };

  int out_pipe[2];
  if (::pipe2(out_pipe, O_CLOEXEC) != 0) return spawn_failed("pipe", errno);
  Fd out_r(out_pipe[0]);
  Fd out_w(out_pipe[1]);
  int status_pipe[2];
  if (::pipe2(status_pipe, O_CLOEXEC) != 0) return spawn_failed("pipe", errno);
  Fd status_r(status_pipe[0]);
  Fd status_w(status_pipe[1]);

  pid_t pid = -1;
  int registry_slot = -1;
  {
    const TerminationSignalsBlocked blocked;  // the child unblocks them in child_main
    pid = ::fork();
    if (pid < 0) return spawn_failed("fork", errno);
    if (pid == 0) {
      child_main(argv.data(), cwd.empty() ? nullptr : cwd.c_str(), stdin_path.c_str(), out_w.get(),
                 status_w.get(), request.stack_bytes);
    }
    ::setpgid(pid,
              pid);  // also done by the child; whichever runs first wins, EACCES after exec is fine
    registry_slot = cleanup::add_process_group(pid);
  }

  result.pid = static_cast<int>(pid);
  out_w.reset();
  status_w.reset();

  Child child(pid, registry_slot);
  const Fd pidfd(open_pidfd(pid));

  std::int32_t msg[2] = {0, 0};
  const bool exec_failed = read_exec_failure(status_r, msg);
  status_r.reset();
  if (exec_failed) {
    child.kill_and_reap();
    return spawn_failed(step_name(msg[0]), msg[1]);
  }

  ::fcntl(out_r.get(), F_SETFL, ::fcntl(out_r.get(), F_GETFL) | O_NONBLOCK);
  OutputBuffer output(request.max_output_bytes);
  const double limit = request.timeout_s;
  bool ended = false;
  bool timed_out = false;
  while (!ended) {
    const double left = limit - seconds_since(start);
    if (left <= 0) {
      timed_out = true;
      break;
    }
    ended = wait_a_little(pid, pidfd, out_r, output, left, child.lost);
  }

  if (timed_out) {
    kill_group(pid, SIGTERM);
    const auto term_sent = Clock::now();
    while (!ended) {
      const double left = request.terminate_grace_s - seconds_since(term_sent);
      if (left <= 0) break;
      ended = wait_a_little(pid, pidfd, out_r, output, left, child.lost);
    }
  }
  // Whatever is left of the group (the child's leftovers, or the child itself
  // when it ignored SIGTERM) gets SIGKILL while the child's pid is still ours.
  child.kill_and_reap();
  wait_for_group_to_die(pid, 2.0);
  drain(out_r, output);
  const bool lost = child.lost;
  const int wait_status = child.status;
  out_r.reset();

  result.output = output.take();
  result.wall_time_s = seconds_since(start);
  set_how_it_ended(result, timed_out, lost, wait_status);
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
