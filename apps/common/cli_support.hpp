// What the command-line tools `foon` and `foon_exec` share: exit codes,
// numbers read from the command line, checks of output paths made before any
// work starts, the text of --version, and the message for a path the file
// system refuses.
//
// Errors: bad input (a number out of range, an output path that exists and is
// not of the kind the option writes, "-" where stdout cannot be meant, a
// symbolic link loop) throws foon::InputError (exit 2); an output location
// that cannot be written (no such folder, a read-only or virtual file system)
// throws foon::IoError (exit 3). Messages start with the option's name.
//
// Header-only (inline): both tools include it, neither links the other.
#pragma once

#include <errno.h>
#include <fcntl.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "foon/error.hpp"
#include "foon/planning/fast_downward_planner.hpp"

namespace foon_cli {

namespace fs = std::filesystem;

// ---- exit codes (the same in every tool) ------------------------------------
inline constexpr int kExitOk = 0;
/// No plan, goal not made, plan not valid, the robot did not make the recipe.
inline constexpr int kExitNotMade = 1;
inline constexpr int kExitBadInput = 2;
/// A planner that is missing, crashes or answers garbage; I/O; a crashed worker.
inline constexpr int kExitSystem = 3;
/// After a signal: 128 + its number (130 for SIGINT, 143 for SIGTERM), as shells report it.
inline constexpr int kExitSignalBase = 128;

/// The exit code of a planner outcome: 0 solved, 1 no plan (unsolvable, time-out),
/// 2 a task past the grounder's documented size limits, 3 a planner that is
/// missing, rejects its input or fails.
inline int exit_code_for(foon::PlanStatus status) {
  switch (status) {
    case foon::PlanStatus::Solved:
      return kExitOk;
    case foon::PlanStatus::Unsolvable:
    case foon::PlanStatus::Timeout:
      return kExitNotMade;
    case foon::PlanStatus::TaskTooLarge:
      return kExitBadInput;
    case foon::PlanStatus::PlannerMissing:
    case foon::PlanStatus::InputRejected:
    case foon::PlanStatus::PlannerError:
      return kExitSystem;
  }
  return kExitSystem;
}

/// A planner outcome that stops a run as a failure of the tool rather than of
/// the trial: a planner failure (exit 3) or a task too large (exit 2).
inline bool stops_the_run(foon::PlanStatus status) {
  const int code = exit_code_for(status);
  return code == kExitSystem || code == kExitBadInput;
}

// ---- numbers ------------------------------------------------------------------

/// A whole number in [min, max] written in decimal digits only (no sign, no
/// spaces). Throws foon::InputError "OPTION takes a whole number from MIN to
/// MAX, not 'TEXT'" otherwise (also for values that do not fit 64 bits).
inline std::uint64_t parse_whole_number(const std::string& option, const std::string& text,
                                        std::uint64_t min, std::uint64_t max) {
  const auto refuse = [&]() -> std::uint64_t {
    throw foon::InputError(option + " takes a whole number from " + std::to_string(min) + " to " +
                           std::to_string(max) + ", not '" + text + "'");
  };
  if (text.empty()) return refuse();
  std::uint64_t value = 0;
  for (char c : text) {
    if (c < '0' || c > '9') return refuse();
    const auto digit = static_cast<std::uint64_t>(c - '0');
    if (value > (std::numeric_limits<std::uint64_t>::max() - digit) / 10) return refuse();
    value = value * 10 + digit;
  }
  if (value < min || value > max) return refuse();
  return value;
}

/// An int in [min, max] (see parse_whole_number; min >= 0).
inline int parse_count(const std::string& option, const std::string& text, int min,
                       int max = std::numeric_limits<int>::max()) {
  return static_cast<int>(parse_whole_number(option, text, static_cast<std::uint64_t>(min),
                                             static_cast<std::uint64_t>(max)));
}

/// A positive, finite number of seconds ("2", "0.5", "1e3"). Throws
/// foon::InputError "OPTION takes a positive number of seconds, not 'TEXT'"
/// for anything else (0, negative, inf, nan, 1e999, trailing text).
inline double parse_seconds(const std::string& option, const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double value = text.empty() ? 0.0 : std::strtod(begin, &end);
  const bool whole = !text.empty() && end == begin + text.size();
  if (!whole || errno == ERANGE || !std::isfinite(value) || !(value > 0.0))
    throw foon::InputError(option + " takes a positive number of seconds, not '" + text + "'");
  return value;
}

/// Seconds as the shortest text that reads back the same ("300", "0.5"), e.g.
/// for the default shown in --help.
inline std::string seconds_text(double s) {
  std::ostringstream out;
  out << std::setprecision(std::numeric_limits<double>::max_digits10) << s;
  std::string text = out.str();
  for (int digits = 1; digits <= std::numeric_limits<double>::max_digits10; ++digits) {
    std::ostringstream shorter;
    shorter << std::setprecision(digits) << s;
    if (std::strtod(shorter.str().c_str(), nullptr) == s) return shorter.str();
  }
  return text;
}

/// --shard I/N: slice I (1-based) of N.
struct Shard {
  int index = 1;
  int count = 1;
};

/// "I/N" with 1 <= I <= N <= INT_MAX. Throws foon::InputError naming the rule.
inline Shard parse_shard(const std::string& option, const std::string& text) {
  constexpr std::uint64_t kMax = static_cast<std::uint64_t>(std::numeric_limits<int>::max());
  const std::string rule = option +
                           " takes I/N, whole numbers with 1 <= I <= N <= " + std::to_string(kMax) +
                           " (e.g. 2/4), not '" + text + "'";
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) throw foon::InputError(rule);
  Shard shard;
  try {
    shard.index = static_cast<int>(parse_whole_number(option, text.substr(0, slash), 1, kMax));
    shard.count = static_cast<int>(parse_whole_number(option, text.substr(slash + 1), 1, kMax));
  } catch (const foon::InputError&) {
    throw foon::InputError(rule);
  }
  if (shard.index > shard.count) throw foon::InputError(rule);
  return shard;
}

/// The trial indices k in 0..trials-1 with k % N == I - 1 (64-bit arithmetic:
/// no overflow for any int trials and shard).
inline std::vector<int> shard_indices(const Shard& shard, int trials) {
  std::vector<int> out;
  for (std::int64_t k = shard.index - 1; k < trials; k += shard.count)
    out.push_back(static_cast<int>(k));
  return out;
}

// ---- paths ----------------------------------------------------------------------

/// "a directory", "a character device", ... for a file type that is not regular.
inline std::string file_type_text(fs::file_type type) {
  switch (type) {
    case fs::file_type::directory:
      return "a directory";
    case fs::file_type::character:
      return "a character device";
    case fs::file_type::block:
      return "a block device";
    case fs::file_type::fifo:
      return "a pipe (FIFO)";
    case fs::file_type::socket:
      return "a socket";
    case fs::file_type::symlink:
      return "a symbolic link";
    case fs::file_type::regular:
      return "a regular file";
    default:
      return "not a regular file";
  }
}

/// The message of a path error that is the user's input, not the system's: a
/// symbolic link loop or a name too long. Empty for other errors.
inline std::string bad_path_text(const std::error_code& ec) {
  if (ec == std::errc::too_many_symbolic_link_levels)
    return "a symbolic link loop (too many levels of symbolic links)";
  if (ec == std::errc::filename_too_long) return "the file name is too long";
  return "";
}

/// For a std::filesystem::filesystem_error: "PATH: a symbolic link loop ..." when it
/// is bad input (see bad_path_text), nullopt when it is a system error.
inline std::optional<std::string> bad_path_message(const fs::filesystem_error& e) {
  const std::string text = bad_path_text(e.code());
  if (text.empty()) return std::nullopt;
  const std::string path = !e.path1().empty() ? e.path1().string() : e.path2().string();
  return path + ": " + text;
}

/// Checks an input path given as `option PATH` before it is read: a symbolic
/// link loop or a name too long is bad input (foon::InputError "OPTION PATH:
/// a symbolic link loop ..."). A missing or unreadable file is left to the reader.
inline void check_input_path(const std::string& option, const std::string& path) {
  if (path.empty()) return;
  std::error_code ec;
  (void)fs::status(path, ec);
  const std::string bad = bad_path_text(ec);
  if (!bad.empty()) throw foon::InputError(option + " " + path + ": " + bad);
}

/// Prints a std::filesystem::filesystem_error after `prefix` ("foon: error: ")
/// on stderr and returns its exit code: 2 for bad input (bad_path_message), else 3.
inline int report_filesystem_error(const fs::filesystem_error& e, const std::string& prefix) {
  const std::optional<std::string> bad = bad_path_message(e);
  std::cerr << prefix << (bad ? *bad : std::string(e.what())) << "\n";
  return bad ? kExitBadInput : kExitSystem;
}

/// Whether a file can be created in `dir`: creates and removes one
/// (".foon-check-XXXXXX"). Throws foon::IoError "cannot write WHAT: cannot
/// create a file in 'DIR': REASON" when it cannot.
inline void check_can_create_in(const fs::path& dir, const std::string& what) {
  std::string tmpl = (dir / ".foon-check-XXXXXX").string();
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back('\0');
  const int fd = ::mkostemp(buf.data(), O_CLOEXEC);
  if (fd < 0) {
    const int err = errno;
    throw foon::IoError("cannot write " + what + ": cannot create a file in '" + dir.string() +
                        "': " + std::strerror(err));
  }
  ::close(fd);
  ::unlink(buf.data());
}

/// An output file option after its check: stdout, or the file to write.
struct OutputFile {
  bool to_stdout = false;
  /// The file to write (a symbolic link resolved, so that the link stays a link).
  fs::path path;
};

/// Whether `path` names this process's stdout itself (/dev/stdout, /dev/fd/1,
/// or the very file stdout is redirected to).
inline bool is_stdout(const std::string& path) {
  struct stat out {
  }, named{};
  return ::fstat(STDOUT_FILENO, &out) == 0 && ::stat(path.c_str(), &named) == 0 &&
         out.st_dev == named.st_dev && out.st_ino == named.st_ino;
}

/// Checks an output file given as `option PATH` before any work starts. "-" is
/// stdout, and so is a path naming stdout itself (/dev/stdout). Another path
/// that exists and is not a regular file (after following links: a device, a
/// folder, a FIFO) is bad input; a file that cannot be created in its folder
/// is an IoError. Nothing is left behind.
inline OutputFile check_output_file(const std::string& option, const std::string& path) {
  if (path == "-" || is_stdout(path)) return OutputFile{true, {}};
  if (path.empty()) throw foon::InputError(option + " needs a file name ('-' for stdout)");
  const std::string what = option + " " + path;
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec && status.type() != fs::file_type::not_found) {
    const std::string bad = bad_path_text(ec);
    if (!bad.empty()) throw foon::InputError(what + ": " + bad);
  }
  OutputFile out{false, fs::path(path)};
  const std::string quoted = "'" + path + "' (" + option + ")";
  if (fs::exists(status)) {
    if (!fs::is_regular_file(status))
      throw foon::InputError(what + ": exists and is " + file_type_text(status.type()) +
                             ", not a regular file (give '-' for stdout)");
    if (fs::is_symlink(fs::symlink_status(path, ec))) {
      const fs::path target = fs::canonical(path, ec);
      if (!ec) out.path = target;
    }
  }
  if (out.path.filename().empty()) throw foon::InputError(what + ": not a file name");
  const fs::path dir = out.path.has_parent_path() ? out.path.parent_path() : fs::path(".");
  (void)fs::status(dir, ec);
  const std::string bad = bad_path_text(ec);
  if (!bad.empty()) throw foon::InputError(what + ": " + bad);
  check_can_create_in(dir, quoted);
  return out;
}

/// Checks an output folder given as `option PATH` before any work starts: "-"
/// is refused (a folder cannot be stdout), an existing path must be a folder
/// in which a file can be created; a missing one must be creatable below its
/// nearest existing ancestor. Creates nothing.
inline void check_output_directory(const std::string& option, const std::string& path) {
  if (path == "-")
    throw foon::InputError(option + " takes a folder; '-' (stdout) is only for output files");
  if (path.empty()) throw foon::InputError(option + " needs a folder name");
  const std::string what = option + " " + path;
  const std::string quoted = "'" + path + "' (" + option + ")";
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec && status.type() != fs::file_type::not_found) {
    const std::string bad = bad_path_text(ec);
    if (!bad.empty()) throw foon::InputError(what + ": " + bad);
  }
  if (fs::exists(status)) {
    if (!fs::is_directory(status))
      throw foon::InputError(what + ": exists and is " + file_type_text(status.type()) +
                             ", not a folder");
    check_can_create_in(path, quoted);
    return;
  }
  // The nearest ancestor that exists must be a folder we can write in.
  fs::path ancestor = fs::absolute(fs::path(path), ec).parent_path();
  while (!ancestor.empty() && !fs::exists(fs::symlink_status(ancestor, ec)) &&
         ancestor != ancestor.root_path())
    ancestor = ancestor.parent_path();
  if (!fs::is_directory(ancestor, ec))
    throw foon::IoError(option + ": cannot create '" + path + "': " + std::strerror(ENOTDIR) +
                        " ('" + ancestor.string() + "' is not a folder)");
  check_can_create_in(ancestor, "'" + path + "' (" + option + ", a folder)");
}

// ---- --version -------------------------------------------------------------------

/// The project's version ("0.1.0") and the git commit the tool was built from
/// ("" when not built from a git checkout; "-dirty" appended when the checkout
/// had changes). Defined in apps/common/build_info.cpp (generated at build time).
const char* build_version();
const char* build_commit();

/// Where the planner's driver comes from, in the order FastDownwardPlanner looks.
inline std::string driver_source(const foon::FastDownwardOptions& options) {
  if (!options.driver.empty()) return "--fast-downward";
  const char* env = std::getenv("FOON_FAST_DOWNWARD");
  if (env != nullptr && *env != '\0') return "FOON_FAST_DOWNWARD";
  return "the built-in default";
}

/// The lines of --version: "TOOL VERSION", "commit HASH" (when known), and the
/// Fast Downward driver and search binary the tool will call (with where each
/// location comes from and whether it is there).
inline std::string version_text(const std::string& tool, const foon::FastDownwardOptions& options) {
  const foon::FastDownwardPlanner planner(options);
  const auto located = [](const fs::path& p) {
    if (p.empty()) return std::string("(none configured)");
    std::error_code ec;
    return p.string() + (fs::exists(p, ec) ? "" : " (missing)");
  };
  std::string out = tool + " " + build_version() + "\n";
  const std::string commit = build_commit();
  out += "commit " +
         (commit.empty() ? std::string("unknown (not built from a git checkout)") : commit) + "\n";
  out += "fast downward driver (pddl backend): " + located(planner.resolved_driver()) + ", from " +
         driver_source(options) + "\n";
  const char* downward = std::getenv("FOON_DOWNWARD");
  const std::string search_source =
      options.driver.empty() && downward != nullptr && *downward != '\0' ? "FOON_DOWNWARD"
                                                                         : "next to the driver";
  out += "fast downward search binary (sas backend, the default): " +
         located(planner.resolved_search_binary()) + ", from " + search_source + "\n";
  return out;
}

}  // namespace foon_cli
