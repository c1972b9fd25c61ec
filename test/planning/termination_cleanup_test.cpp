// foon/planning/termination_cleanup.hpp in a child process of the test: after
// SIGTERM the registered process group is dead, the registered folder is gone
// with everything below it (symbolic links removed, not followed), the exit
// code is 143; a signal that was ignored before the install stays ignored.
// End to end through the tools: test/apps/cli_contract_test.cpp.
#include "foon/planning/termination_cleanup.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/process_gone.hpp"

namespace {

namespace fs = std::filesystem;
using foon::test::process_gone;
using foon::test::process_gone_soon;

/// In the forked child: what the tool would have running and on disk, then the signals.
[[noreturn]] void child(const fs::path& base) {
  ::signal(SIGHUP, SIG_IGN);  // as under nohup: stays ignored
  foon::install_termination_cleanup();
  const fs::path work = base / "work";
  fs::create_directories(work / "a" / "b" / "c");
  for (int i = 0; i < 300; ++i)
    std::ofstream(work / "a" / ("file_" + std::to_string(i))) << i;  // > one getdents buffer
  std::ofstream(work / "a" / "b" / "c" / "deep") << "deep\n";
  fs::create_symlink(base / "outside", work / "link_to_outside");
  foon::cleanup::add_directory(work);
  const pid_t leader = ::fork();
  if (leader == 0) {
    ::setpgid(0, 0);
    ::execl("/bin/sleep", "sleep", "100", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::setpgid(leader, leader);
  foon::cleanup::add_process_group(leader);
  std::ofstream(base / "leader.pid") << leader << "\n";
  ::raise(SIGHUP);
  std::ofstream(base / "after_sighup") << "still running\n";
  ::raise(SIGTERM);
  ::_exit(0);  // not reached: the handler exits with 143
}

TEST(TerminationCleanup, SigtermKillsTheGroupRemovesTheFolderAndExits143) {
  const fs::path base =
      fs::temp_directory_path() / ("foon_termination_cleanup_" + std::to_string(::getpid()));
  fs::remove_all(base);
  fs::create_directories(base / "outside");
  std::ofstream(base / "outside" / "keep") << "not below the registered folder\n";
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) child(base);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal "
                                 << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGTERM);
  EXPECT_TRUE(fs::exists(base / "after_sighup")) << "SIGHUP was ignored before the install";
  pid_t leader = 0;
  std::ifstream(base / "leader.pid") >> leader;
  ASSERT_GT(leader, 0);
  EXPECT_TRUE(process_gone_soon(leader));
  EXPECT_FALSE(fs::exists(fs::symlink_status(base / "work")));
  EXPECT_EQ(std::ifstream(base / "outside" / "keep").peek(), 'n');  // the link was not followed
  if (!process_gone(leader)) ::kill(leader, SIGKILL);
  fs::remove_all(base);
}

TEST(TerminationCleanup, RemovedEntriesAreLeftAlone) {
  const fs::path base =
      fs::temp_directory_path() / ("foon_termination_removed_" + std::to_string(::getpid()));
  fs::remove_all(base);
  fs::create_directories(base / "kept");
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    foon::install_termination_cleanup();
    const int slot = foon::cleanup::add_directory(base / "kept");
    foon::cleanup::remove_directory(
        slot);  // done with it, as a TemporaryDirectory that kept its folder
    ::raise(SIGINT);
    ::_exit(0);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGINT);
  EXPECT_TRUE(fs::is_directory(base / "kept"));
  fs::remove_all(base);
}

}  // namespace
