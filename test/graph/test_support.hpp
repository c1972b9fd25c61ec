// Helpers shared by the graph-layer tests.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "foon/graph/foon_graph.hpp"
#include "foon/graph/foon_reader.hpp"

namespace foon::test {

namespace fs = std::filesystem;

inline fs::path data_path(const std::string& name) {
  return fs::path(FOON_TEST_DATA_DIR) / "graph" / name;
}

inline std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

inline void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

/// A fresh, empty folder for one test (under FOON_TEST_TMP when ctest sets it).
inline fs::path temp_dir(const std::string& name) {
  const char* base = std::getenv("FOON_TEST_TMP");
  fs::path dir = base != nullptr && *base != '\0' ? fs::path(base) : fs::temp_directory_path();
  dir /= "foon_graph_tests";
  dir /= name;
  std::error_code ec;
  fs::remove_all(dir, ec);
  fs::create_directories(dir);
  return dir;
}

/// The dataset folder from FOON_DATASET_DIR, or nullopt when the variable is unset
/// (callers then GTEST_SKIP). A set variable that names no folder is a failure.
inline std::optional<fs::path> dataset_dir() {
  const char* value = std::getenv("FOON_DATASET_DIR");
  if (value == nullptr || *value == '\0') return std::nullopt;
  return fs::path(value);
}

/// The dataset's FOON files (*.txt), sorted by name.
inline std::vector<fs::path> dataset_files(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().extension() == ".txt")
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

/// Reads a dataset file the way the dataset needs it: malformed units left out.
inline FoonGraph read_dataset_file(const fs::path& path,
                                   std::vector<ParseError>* skipped = nullptr) {
  ReadOptions options;
  options.skip_invalid_units = true;
  return read_foon_file(path, options, skipped);
}

/// Object node built from type and state names (ids "1", "2", ...).
inline ObjectNode make_node(const std::string& type, const std::vector<std::string>& states = {},
                            const std::string& type_id = "1") {
  ObjectNode node;
  node.type_id = type_id;
  node.type = type;
  int id = 0;
  for (const auto& s : states) {
    ObjectState state;
    state.id = std::to_string(++id);
    state.name = s;
    node.states.push_back(state);
  }
  return node;
}

}  // namespace foon::test
