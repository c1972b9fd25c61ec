// Tests of the planning layer's subprocess runner: output and exit code are
// captured; stdin is read relative to the working directory; a missing
// program, working directory or stdin file is SpawnFailed naming its step;
// the child leads its own process group, starts with the usual signal
// dispositions and no blocked signals even when this process ignores or
// blocks them, and gets the stack limit asked for while this process keeps
// its own; a child past its limit is killed as TimedOut. A pending
// subprocess gets its input when it is ready, is killed and reaped when
// never finished, and tells when it ended by itself.
#include "planning/subprocess.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <stdexcept>
#include <string>

namespace {

using foon::detail::PendingSubprocess;
using foon::detail::run_subprocess;
using foon::detail::SubprocessRequest;
using foon::detail::SubprocessResult;
using foon::detail::TemporaryDirectory;

SubprocessRequest shell(const std::string& script) {
  SubprocessRequest r;
  r.argv = {"/bin/sh", "-c", script};
  r.timeout_s = 20.0;
  return r;
}

TEST(Subprocess, OutputAndExitCodeAreCaptured) {
  const SubprocessResult r = run_subprocess(shell("echo out; echo err >&2; exit 3"));
  ASSERT_EQ(r.end, SubprocessResult::End::Exited);
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.output.find("out\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("err\n"), std::string::npos) << r.output;
}

TEST(Subprocess, StdinIsReadFromTheWorkingDirectory) {
  const TemporaryDirectory dir("foon-subprocess-test-");
  std::ofstream(dir.path() / "in.txt") << "from the file\n";
  SubprocessRequest r;
  r.argv = {"/bin/cat"};
  r.working_directory = dir.path();
  r.stdin_path = "in.txt";
  const SubprocessResult run = run_subprocess(r);
  ASSERT_EQ(run.end, SubprocessResult::End::Exited);
  EXPECT_EQ(run.output, "from the file\n");
}

TEST(Subprocess, WhatCannotBeStartedNamesItsStep) {
  const TemporaryDirectory dir("foon-subprocess-test-");
  SubprocessRequest no_program;
  no_program.argv = {(dir.path() / "no-such-program").string()};
  const SubprocessResult a = run_subprocess(no_program);
  EXPECT_EQ(a.end, SubprocessResult::End::SpawnFailed);
  EXPECT_EQ(a.error_step, "exec");
  EXPECT_EQ(a.error, ENOENT);

  SubprocessRequest no_dir = shell("true");
  no_dir.working_directory = dir.path() / "no-such-folder";
  const SubprocessResult b = run_subprocess(no_dir);
  EXPECT_EQ(b.end, SubprocessResult::End::SpawnFailed);
  EXPECT_EQ(b.error_step, "chdir");

  SubprocessRequest no_stdin = shell("true");
  no_stdin.stdin_path = dir.path() / "no-such-file";
  const SubprocessResult c = run_subprocess(no_stdin);
  EXPECT_EQ(c.end, SubprocessResult::End::SpawnFailed);
  EXPECT_EQ(c.error_step, "open stdin");
  EXPECT_EQ(c.error, ENOENT);
}

TEST(Subprocess, TheChildLeadsItsOwnProcessGroup) {
  // Field 5 of /proc/PID/stat is the process group.
  const SubprocessResult r = run_subprocess(shell("cut -d' ' -f5 /proc/$$/stat"));
  ASSERT_EQ(r.end, SubprocessResult::End::Exited);
  EXPECT_EQ(r.output, std::to_string(r.pid) + "\n");
}

TEST(Subprocess, TheChildStartsWithDefaultSignalsWhenThisProcessIgnoresOrBlocksThem) {
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  struct sigaction before {};
  ASSERT_EQ(::sigaction(SIGUSR1, &ignore, &before), 0);
  sigset_t usr2;
  sigemptyset(&usr2);
  sigaddset(&usr2, SIGUSR2);
  sigset_t mask_before;
  ASSERT_EQ(::pthread_sigmask(SIG_BLOCK, &usr2, &mask_before), 0);
  // A shell cannot undo a signal ignored on entry: only the default kills it.
  const SubprocessResult ignored = run_subprocess(shell("kill -USR1 $$; sleep 0.2; exit 0"));
  const SubprocessResult blocked = run_subprocess(shell("kill -USR2 $$; sleep 0.2; exit 0"));
  ::pthread_sigmask(SIG_SETMASK, &mask_before, nullptr);
  ::sigaction(SIGUSR1, &before, nullptr);
  ASSERT_EQ(ignored.end, SubprocessResult::End::Signaled) << ignored.output;
  EXPECT_EQ(ignored.signal, SIGUSR1);
  ASSERT_EQ(blocked.end, SubprocessResult::End::Signaled) << blocked.output;
  EXPECT_EQ(blocked.signal, SIGUSR2);
}

TEST(Subprocess, TheChildGetsTheStackLimitAskedForAndThisProcessKeepsItsOwn) {
  struct rlimit original {};
  ASSERT_EQ(::getrlimit(RLIMIT_STACK, &original), 0);
  const rlim_t wanted = rlim_t{64} << 20;
  ASSERT_TRUE(original.rlim_max == RLIM_INFINITY || original.rlim_max >= wanted)
      << "this machine's hard stack limit is below 64 MiB";
  struct rlimit ours = original;
  ours.rlim_cur = rlim_t{8} << 20;  // below what the child asks for
  ASSERT_EQ(::setrlimit(RLIMIT_STACK, &ours), 0);
  SubprocessRequest r = shell("ulimit -s");
  r.stack_bytes = static_cast<std::size_t>(wanted);
  const SubprocessResult run = run_subprocess(r);
  struct rlimit after {};
  ::getrlimit(RLIMIT_STACK, &after);
  ::setrlimit(RLIMIT_STACK, &original);
  ASSERT_EQ(run.end, SubprocessResult::End::Exited);
  EXPECT_EQ(run.output, std::to_string(wanted / 1024) + "\n");  // ulimit -s is in KiB
  EXPECT_EQ(after.rlim_cur, ours.rlim_cur);
}

TEST(Subprocess, AChildPastItsLimitIsKilled) {
  SubprocessRequest r = shell("sleep 30");
  r.timeout_s = 0.2;
  const SubprocessResult run = run_subprocess(r);
  EXPECT_EQ(run.end, SubprocessResult::End::TimedOut);
  EXPECT_LT(run.wall_time_s, 10.0);
}

TEST(PendingSubprocess, TheInputIsWrittenWhenItIsReady) {
  SubprocessRequest r;
  r.argv = {"/bin/cat"};
  PendingSubprocess pending(r);
  ASSERT_TRUE(pending.started());
  EXPECT_TRUE(pending.waiting());  // cat waits for its input
  std::string input;
  for (int i = 0; i < 20000; ++i) input += "line " + std::to_string(i) + "\n";  // > a socket buffer
  const SubprocessResult run = pending.finish(input, 20.0);
  ASSERT_EQ(run.end, SubprocessResult::End::Exited);
  EXPECT_EQ(run.exit_code, 0);
  EXPECT_EQ(run.output, input);
  EXPECT_FALSE(pending.waiting());
  EXPECT_THROW(pending.finish("again", 1.0), std::logic_error);
}

TEST(PendingSubprocess, OneNeverFinishedIsKilledAndReaped) {
  pid_t pid = -1;
  {
    SubprocessRequest r;
    r.argv = {"/bin/cat"};
    const PendingSubprocess pending(r);
    ASSERT_TRUE(pending.started());
    pid = pending.pid();
    ASSERT_GT(pid, 0);
  }
  EXPECT_NE(::kill(pid, 0), 0);  // reaped: no such process
  EXPECT_EQ(errno, ESRCH);
}

TEST(PendingSubprocess, OneThatEndedByItselfIsNotWaiting) {
  PendingSubprocess pending(shell("exit 4"));
  ASSERT_TRUE(pending.started());
  for (int i = 0; i < 2000 && pending.waiting(); ++i) ::usleep(1000);
  EXPECT_FALSE(pending.waiting());
  const SubprocessResult run = pending.finish("ignored", 5.0);
  ASSERT_EQ(run.end, SubprocessResult::End::Exited);
  EXPECT_EQ(run.exit_code, 4);
}

TEST(PendingSubprocess, AProgramThatCannotBeStartedIsSpawnFailed) {
  SubprocessRequest r;
  r.argv = {"/nonexistent/foon-no-such-program"};
  PendingSubprocess pending(r);
  EXPECT_FALSE(pending.started());
  EXPECT_FALSE(pending.waiting());
  EXPECT_EQ(pending.pid(), -1);
  const SubprocessResult run = pending.finish("x", 1.0);
  EXPECT_EQ(run.end, SubprocessResult::End::SpawnFailed);
  EXPECT_EQ(run.error_step, "exec");
}

}  // namespace
