// Helpers of the fuzz regression tests (test/<layer>/*_fuzz_regression_test.cpp):
// the inputs of a folder (a fuzzer's seed corpus in fuzz/corpus/, or the
// inputs a fuzzer once failed on, beside the tests in test/data/) and their bytes.
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace foon::test {

/// The regular files of `dir` (not recursive) whose name ends in `extension`
/// (all files when it is empty), sorted by name. Throws std::runtime_error
/// when `dir` is no folder, so a moved corpus cannot pass as an empty one.
inline std::vector<std::filesystem::path> fuzz_inputs_in(const std::filesystem::path& dir,
                                                         const std::string& extension = "") {
  if (!std::filesystem::is_directory(dir)) throw std::runtime_error("no folder " + dir.string());
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    if (!extension.empty() && e.path().extension() != extension) continue;
    out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// The bytes of a file; throws std::runtime_error when it cannot be read.
inline std::string read_fuzz_input(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace foon::test
