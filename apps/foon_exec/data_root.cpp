// foon_exec's data root: see data_root.hpp.
#include "data_root.hpp"

#include <cstdlib>
#include <vector>

#include "foon/error.hpp"

#ifndef FOON_BUILD_TREE_DATA_ROOT
#define FOON_BUILD_TREE_DATA_ROOT ""
#endif

namespace foon_exec {
namespace fs = std::filesystem;

bool is_data_root(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir / "data" / "recipes", ec) &&
         fs::exists(dir / "pddl" / "micro_domain.pddl", ec);
}

namespace {

fs::path search_data_root() {
  if (const char* env = std::getenv("FOON_DATA_ROOT"); env && *env && is_data_root(env)) return env;
  std::vector<fs::path> starts;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) starts.push_back(exe.parent_path());
  const fs::path cwd = fs::current_path(ec);
  if (!ec) starts.push_back(cwd);
  for (fs::path dir : starts) {
    for (; !dir.empty(); dir = dir.parent_path()) {
      if (is_data_root(dir)) return dir;
      if (is_data_root(dir / "share" / "foon")) return dir / "share" / "foon";
      if (dir == dir.parent_path()) break;
    }
  }
  const fs::path build_tree(FOON_BUILD_TREE_DATA_ROOT);
  if (!build_tree.empty() && is_data_root(build_tree)) return build_tree;
  return {};
}

}  // namespace

fs::path find_data_root(const std::string& given) {
  if (!given.empty()) {
    if (!is_data_root(given))
      throw foon::IoError("--data-root " + given +
                          " has no data/recipes and pddl/micro_domain.pddl");
    return given;
  }
  fs::path found = search_data_root();
  if (found.empty())
    throw foon::IoError(
        "cannot find the data root (a folder with data/recipes and pddl/micro_domain.pddl) "
        "beside or above the executable (an install's share/foon) or the working directory; "
        "set FOON_DATA_ROOT to the folder holding them");
  return found;
}

fs::path find_data_root_or_empty() { return search_data_root(); }

}  // namespace foon_exec
