// foon_cli::build_version() and build_commit() (cli_support.hpp), from the
// header cmake/app_build_info.cmake writes at build time. In a file of its own
// so that a new commit recompiles only this.
#include "cli_support.hpp"
#include "foon_app_build_info.hpp"

namespace foon_cli {

const char* build_version() { return FOON_APP_VERSION; }
const char* build_commit() { return FOON_APP_COMMIT; }

}  // namespace foon_cli
