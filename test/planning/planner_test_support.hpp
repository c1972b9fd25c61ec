// Shared by the planner tests: scratch directories and scoped environment variables.
#pragma once

#include <stdlib.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace foon::test {

/// $FOON_TEST_TMP (set by ctest) or the system temporary directory.
inline std::filesystem::path scratch_root() {
  const char* env = std::getenv("FOON_TEST_TMP");
  std::filesystem::path root = (env != nullptr && *env != '\0')
                                   ? std::filesystem::path(env)
                                   : std::filesystem::temp_directory_path();
  std::filesystem::create_directories(root);
  return root;
}

/// A fresh directory "<prefix>-<tag>-XXXXXX", removed with its contents at the end of the scope.
class ScratchDir {
 public:
  ScratchDir(const std::string& prefix, const std::string& tag) {
    std::string tmpl = (scratch_root() / (prefix + "-" + tag + "-XXXXXX")).string();
    std::vector<char> buf(tmpl.begin(), tmpl.end());
    buf.push_back('\0');
    if (::mkdtemp(buf.data()) == nullptr) throw std::runtime_error("mkdtemp failed for " + tmpl);
    path_ = buf.data();
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// Sets (or unsets, with nullptr) an environment variable for the scope.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    const char* old = std::getenv(name);
    had_ = old != nullptr;
    if (had_) old_ = old;
    if (value != nullptr) {
      ::setenv(name, value, 1);
    } else {
      ::unsetenv(name);
    }
  }
  ~ScopedEnv() {
    if (had_) {
      ::setenv(name_.c_str(), old_.c_str(), 1);
    } else {
      ::unsetenv(name_.c_str());
    }
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  std::string name_;
  std::string old_;
  bool had_ = false;
};

}  // namespace foon::test
