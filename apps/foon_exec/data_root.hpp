// The data root of foon_exec: the folder holding data/recipes, data/scenes,
// pddl/ and robots/ (a source tree, or an install's <prefix>/share/foon).
//
// Looked for, in this order:
//   1. the folder given (--data-root); one that is not a data root is bad input;
//   2. FOON_DATA_ROOT, when it names a data root;
//   3. the ancestors of the executable: the folder itself or its share/foon
//      (an installed tree, wherever its prefix is moved);
//   4. the ancestors of the working directory, the same way;
//   5. the source tree the build was configured from, when it still exists
//      (a build folder outside the source tree, as colcon makes).
// Errors: foon::IoError naming what was looked for.
#pragma once

#include <filesystem>
#include <string>

namespace foon_exec {

/// True when dir holds data/recipes and pddl/micro_domain.pddl.
bool is_data_root(const std::filesystem::path& dir);

/// The data root (see above); throws foon::IoError when none is found.
std::filesystem::path find_data_root(const std::string& given = {});

/// Like find_data_root but empty instead of throwing.
std::filesystem::path find_data_root_or_empty();

}  // namespace foon_exec
