// FastDownwardPlanner: one call = one private directory with domain.pddl and
// problem.pddl, the driver run there as
//   <driver> [--alias A] domain.pddl problem.pddl [--search S]
// (through the Python of the driver's virtual environment when the driver is a
// .py file), then sas_plan (or the last sas_plan.N) and the log interpreted.
//
// Exit codes of the driver (it passes on those of its components, see
// driver/returncodes.py of Fast Downward) and what they become:
//   0       plan found                      -> Solved (PlannerError if no plan file)
//   1-3     plan found, portfolio hit limit -> Solved when a plan file exists
//   10      translator: unsolvable          -> Unsolvable
//   11      search: proven unsolvable       -> Unsolvable
//   12      search incomplete, no plan      -> Unsolvable (message says so)
//   13      no plan within the cost bound   -> Unsolvable
//   20-24   out of memory / time            -> PlannerError naming the limit
//   30-39   critical / input errors         -> InputRejected when the translator
//           failed on the PDDL (its error lines in the message), else PlannerError
//   other / killed by a signal              -> PlannerError
// Observed with up-fast-downward 1.0.0: undefined object or predicate, syntax
// error, domain-name mismatch -> 31; unknown type -> 30 (Python traceback);
// unsupported feature (lmcut with axioms from a disjunctive goal) -> 34; bad
// search string -> 33.
//
// The sas backend is in fast_downward_sas_backend.cpp; helpers both use in
// fast_downward_run.cpp.
#include "foon/planning/fast_downward_planner.hpp"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string_view>
#include <system_error>
#include <vector>

#include "foon/error.hpp"
#include "foon/pddl/parser.hpp"
#include "foon/pddl/plan.hpp"
#include "foon/pddl/writer.hpp"
#include "foon_build_config.hpp"
#include "planning/fast_downward_run.hpp"
#include "planning/search_ahead.hpp"
#include "planning/subprocess.hpp"

namespace foon {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using namespace detail;

// ---- driver resolution --------------------------------------------------------

/// `<venv>/bin/python` of the virtual environment `file` lives in (searched
/// upwards from its real path), empty when it is in none.
fs::path venv_python_for(const fs::path& file) {
  std::error_code ec;
  fs::path dir = fs::canonical(file, ec);
  if (ec) return {};
  dir = dir.parent_path();
  while (true) {
    for (const char* name : {"python", "python3"}) {
      const fs::path python = dir / "bin" / name;
      if (fs::exists(dir / "pyvenv.cfg", ec) && fs::is_regular_file(python, ec) &&
          ::access(python.c_str(), X_OK) == 0) {
        return python;
      }
    }
    if (!dir.has_relative_path()) break;
    dir = dir.parent_path();
  }
  return {};
}

bool mentions_translator_error(const std::string& log) {
  for (const char* pattern :
       {"Undefined ", "Error:", "error:", "Traceback", "Could not parse", "does not match"}) {
    if (log.find(pattern) != std::string::npos) return true;
  }
  return false;
}

// ---- outcome ------------------------------------------------------------------

void interpret_exit(PlanResult& result, int code, const fs::path& work_dir) {
  const std::string& log = result.log;
  auto take_plan = [&]() -> bool {
    PlanFile file = read_last_plan(work_dir);
    if (!file.found) return false;
    if (!file.plan) {
      result.status = PlanStatus::PlannerError;
      result.message = file.error;
      return true;
    }
    result.status = PlanStatus::Solved;
    result.cost = file.plan->cost.value_or(static_cast<double>(file.plan->steps.size()));
    result.steps = std::move(file.plan->steps);
    result.message.clear();
    return true;
  };

  if (code >= 0 && code <= 3) {
    if (take_plan()) return;
    result.status = PlanStatus::PlannerError;
    result.message = with_lines(
        "Fast Downward exited with " + code_text(code) + " (plan found) but wrote no sas_plan file",
        last_lines(log, 10));
    return;
  }
  if (classify_no_plan_exit_code(code, result)) return;
  if (code >= 30 && code <= 39) {
    const std::optional<int> translate = component_exit_code(log, "translate");
    const std::optional<int> search = component_exit_code(log, "search");
    // Without the driver's "translate exit code" line (another driver, or a
    // fake), the translator's own codes and error lines decide.
    const bool translator_failed =
        translate ? *translate != 0
                  : (!search && (code == 30 || code == 31) && mentions_translator_error(log));
    if (translator_failed) {
      result.status = PlanStatus::InputRejected;
      result.message = with_lines("Fast Downward rejected the PDDL (" + code_text(code) + ")",
                                  error_lines(log, "Running translator", "translate"));
      return;
    }
    result.status = PlanStatus::PlannerError;
    std::string what = "Fast Downward failed (" + code_text(code) + ")";
    if (code == 34) {
      what +=
          "; the search configuration does not support a feature of the task (e.g. "
          "lmcut() and the axioms a disjunctive goal becomes: try search \"astar(blind())\" "
          "or alias lama-first)";
    } else if (code == 33) {
      what += "; check the search configuration";
    }
    if (code >= 35 && !search) {
      // The driver itself: its argument parser says "fast-downward.py: error: ...".
      std::vector<std::string> lines;
      for (std::string& l : split_lines(log)) {
        if (l.find("error") != std::string::npos || l.find("Error") != std::string::npos) {
          lines.push_back(trim(l));
        }
      }
      result.message = with_lines(what, lines.empty() ? last_lines(log, 10) : lines);
      return;
    }
    result.message = with_lines(what, error_lines(log, "Running search", "search"));
    return;
  }
  // The driver exits with a component's negative return code (a signal) modulo 256.
  for (const char* component : {"translate", "search", "validate"}) {
    const std::optional<int> c = component_exit_code(log, component);
    if (c && *c < 0) {
      result.status = PlanStatus::PlannerError;
      result.message = std::string("Fast Downward's ") + component + " crashed with " +
                       signal_text(-*c) + " (driver exit code " + std::to_string(code) + ")";
      return;
    }
  }
  result.status = PlanStatus::PlannerError;
  result.message =
      with_lines("Fast Downward failed with unexpected exit code " + std::to_string(code),
                 last_lines(log, 10));
}

PlanResult missing(std::string message) { return planner_missing(std::move(message)); }

/// The driver to run and the interpreter before it (a .py driver runs with
/// its virtual environment's Python, else python3 on PATH) in `argv`; or
/// the result that says why it cannot run.
std::optional<PlanResult> driver_command(const fs::path& configured, const char* source,
                                         fs::path& driver, std::vector<std::string>& argv) {
  std::error_code ec;
  driver = fs::absolute(configured, ec);
  if (ec || !fs::exists(driver, ec)) {
    return missing("Fast Downward driver '" + configured.string() + "' (from " + source +
                   ") does not exist");
  }
  if (!fs::is_regular_file(driver, ec)) {
    return missing("Fast Downward driver '" + configured.string() + "' (from " + source +
                   ") is not a file");
  }
  if (driver.extension() == ".py") {
    if (::access(driver.c_str(), R_OK) != 0) {
      return missing("Fast Downward driver '" + configured.string() + "' (from " + source +
                     ") is not readable");
    }
    fs::path python = venv_python_for(driver);
    if (python.empty()) python = detail::find_executable_in_path("python3");
    if (python.empty()) {
      return missing("no Python to run the Fast Downward driver '" + configured.string() +
                     "': it is in no virtual environment and python3 is not on PATH");
    }
    argv.push_back(python.string());
  } else if (::access(driver.c_str(), X_OK) != 0) {
    return missing("Fast Downward driver '" + configured.string() + "' (from " + source +
                   ") is not executable");
  }
  return std::nullopt;
}

/// Reads how the driver's run ended into `result`.
void read_driver_run(PlanResult& result, const detail::SubprocessResult& run,
                     const std::string& program, const char* source, double timeout_s,
                     const fs::path& work) {
  switch (run.end) {
    case detail::SubprocessResult::End::SpawnFailed:
      if (run.error_step == "exec" &&
          (run.error == ENOENT || run.error == EACCES || run.error == ENOEXEC ||
           run.error == ENOTDIR || run.error == ELOOP)) {
        result = missing("cannot execute '" + program + "' (from " + source +
                         "): " + std::strerror(run.error));
      } else {
        result.status = PlanStatus::PlannerError;
        result.message = "cannot start Fast Downward ('" + program + "'): " + run.error_step +
                         " failed: " + std::strerror(run.error);
      }
      break;
    case detail::SubprocessResult::End::TimedOut:
      result.status = PlanStatus::Timeout;
      result.message = "Fast Downward did not finish within the time limit of " +
                       format_seconds(timeout_s) + " s and was killed";
      break;
    case detail::SubprocessResult::End::Signaled:
      result.status = PlanStatus::PlannerError;
      result.message = "Fast Downward crashed with " + signal_text(run.signal);
      break;
    case detail::SubprocessResult::End::StatusLost:
      result.status = PlanStatus::PlannerError;
      result.message =
          "the exit status of Fast Downward could not be read (is SIGCHLD ignored in this "
          "process?)";
      break;
    case detail::SubprocessResult::End::Exited:
      result.statistics.exit_code = run.exit_code;
      interpret_exit(result, run.exit_code, work);
      break;
  }
}

}  // namespace

std::string_view to_string(FastDownwardOptions::Backend backend) {
  switch (backend) {
    case FastDownwardOptions::Backend::Sas:
      return "sas";
    case FastDownwardOptions::Backend::Pddl:
      return "pddl";
  }
  return "unknown";
}

std::optional<FastDownwardOptions::Backend> parse_backend(std::string_view name) {
  if (name == "sas") return FastDownwardOptions::Backend::Sas;
  if (name == "pddl") return FastDownwardOptions::Backend::Pddl;
  return std::nullopt;
}

FastDownwardPlanner::FastDownwardPlanner(FastDownwardOptions options)
    : options_(std::move(options)) {
  if (!(options_.timeout_s > 0) || !std::isfinite(options_.timeout_s)) {
    throw Error("FastDownwardOptions::timeout_s must be a positive number of seconds, got " +
                format_seconds(options_.timeout_s));
  }
  if (options_.stack_bytes != 0 && options_.stack_bytes < (std::size_t{1} << 20)) {
    throw Error("FastDownwardOptions::stack_bytes must be 0 (inherit) or at least 1 MiB, got " +
                std::to_string(options_.stack_bytes));
  }
  pddl::validate(options_.pair_check);
  if (options_.start_search_ahead) {
    ahead_ = std::make_shared<detail::SearchAhead>();
    start_search_ahead_now();  // for the first call
  }
}

fs::path FastDownwardPlanner::installed_driver() {
  // <prefix>/bin/<program> -> <prefix>/<libdir>/foon/fast-downward/venv/lib/python3.*/
  // site-packages/up_fast_downward/downward/fast-downward.py
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec || exe.parent_path().empty()) return {};
  const fs::path lib = exe.parent_path().parent_path() / FOON_INSTALL_LIBDIR / "foon" /
                       "fast-downward" / "venv" / "lib";
  if (!fs::is_directory(lib, ec)) return {};
  std::vector<fs::path> found;
  for (const fs::directory_entry& entry : fs::directory_iterator(lib, ec)) {
    const fs::path driver =
        entry.path() / "site-packages" / "up_fast_downward" / "downward" / "fast-downward.py";
    if (entry.path().filename().string().rfind("python3", 0) == 0 &&
        fs::is_regular_file(driver, ec))
      found.push_back(driver);
  }
  if (found.empty()) return {};
  return *std::min_element(found.begin(), found.end());
}

fs::path FastDownwardPlanner::built_in_driver() {
  fs::path installed = installed_driver();
  if (!installed.empty()) return installed;
  return fs::path(FOON_BUILT_IN_FAST_DOWNWARD_DRIVER);
}

fs::path FastDownwardPlanner::resolved_driver() const {
  if (!options_.driver.empty()) return options_.driver;
  const char* env = std::getenv("FOON_FAST_DOWNWARD");
  if (env != nullptr && *env != '\0') return fs::path(env);
  return built_in_driver();
}

fs::path FastDownwardPlanner::search_binary_for_driver(const fs::path& driver) {
  if (driver.empty()) return {};
  return driver.parent_path() / "builds" / "release" / "bin" / "downward";
}

fs::path FastDownwardPlanner::resolved_search_binary() const {
  if (!options_.search_binary.empty()) return options_.search_binary;
  if (!options_.driver.empty()) return search_binary_for_driver(options_.driver);
  const char* env = std::getenv("FOON_DOWNWARD");
  if (env != nullptr && *env != '\0') return fs::path(env);
  return search_binary_for_driver(resolved_driver());
}

PlanResult FastDownwardPlanner::solve(const pddl::Domain& domain, const pddl::Problem& problem) {
  return solve_model(domain, problem, options_.timeout_s);
}

PlanResult FastDownwardPlanner::solve_within(const pddl::Domain& domain,
                                             const pddl::Problem& problem, double time_limit_s) {
  if (!(time_limit_s > 0) || !std::isfinite(time_limit_s))
    throw Error("a planner call's time limit must be a positive number of seconds, got " +
                format_seconds(time_limit_s));
  return solve_model(domain, problem, std::min(time_limit_s, options_.timeout_s));
}

PlanResult FastDownwardPlanner::solve_model(const pddl::Domain& domain,
                                            const pddl::Problem& problem, double timeout_s) {
  PlanResult result =
      options_.backend == FastDownwardOptions::Backend::Sas
          ? solve_with_search_binary(&domain, &problem, nullptr, nullptr, nullptr, timeout_s)
          : solve_with_driver(pddl::write_domain(domain), pddl::write_problem(problem), &domain,
                              &problem, nullptr, timeout_s);
  if (options_.on_result) options_.on_result(result);
  return result;
}

PlanResult FastDownwardPlanner::solve_text(const std::string& domain_pddl,
                                           const std::string& problem_pddl) {
  PlanResult result = solve_text_unreported(domain_pddl, problem_pddl);
  if (options_.on_result) options_.on_result(result);
  return result;
}

PlanResult FastDownwardPlanner::solve_text_unreported(const std::string& domain_pddl,
                                                      const std::string& problem_pddl) {
  const bool sas = options_.backend == FastDownwardOptions::Backend::Sas;
  if (!sas && !options_.validate_plans) {
    return solve_with_driver(domain_pddl, problem_pddl, nullptr, nullptr, nullptr,
                             options_.timeout_s);
  }
  std::optional<pddl::Domain> domain;
  std::optional<pddl::Problem> problem;
  std::string parse_error;
  try {
    domain = pddl::parse_domain(domain_pddl, "domain.pddl");
    problem = pddl::parse_problem(problem_pddl, *domain, "problem.pddl");
  } catch (const ParseError& e) {
    parse_error = e.what();
  }
  const std::string* error = parse_error.empty() ? nullptr : &parse_error;
  const pddl::Domain* d = error ? nullptr : &*domain;
  const pddl::Problem* p = error ? nullptr : &*problem;
  if (sas)
    return solve_with_search_binary(d, p, error, &domain_pddl, &problem_pddl, options_.timeout_s);
  return solve_with_driver(domain_pddl, problem_pddl, d, p, error, options_.timeout_s);
}

PlanResult FastDownwardPlanner::solve_with_driver(
    const std::string& domain_pddl, const std::string& problem_pddl, const pddl::Domain* domain,
    const pddl::Problem* problem, const std::string* parse_error, double timeout_s) {
  const auto start = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  auto finish = [&](PlanResult r) {
    r.wall_time_s = elapsed();
    return r;
  };

  // ---- which program to run
  const fs::path configured = resolved_driver();
  const char* source =
      !options_.driver.empty() ? "FastDownwardOptions::driver"
      : (std::getenv("FOON_FAST_DOWNWARD") != nullptr && *std::getenv("FOON_FAST_DOWNWARD") != '\0')
          ? "FOON_FAST_DOWNWARD"
          : "the built-in default";
  if (configured.empty()) {
    return finish(
        missing("Fast Downward is not configured (no FastDownwardOptions::driver, "
                "no FOON_FAST_DOWNWARD, no built-in default)"));
  }
  std::vector<std::string> argv;
  fs::path driver;
  if (std::optional<PlanResult> problem_with_it = driver_command(configured, source, driver, argv))
    return finish(std::move(*problem_with_it));
  argv.push_back(driver.string());
  if (!options_.alias.empty()) {
    argv.insert(argv.end(), {"--alias", options_.alias});
  }
  argv.insert(argv.end(), {"domain.pddl", "problem.pddl"});
  if (options_.alias.empty()) argv.insert(argv.end(), {"--search", options_.search});

  // ---- run it in a private directory (failing to make one is an outcome, not
  // an exception: the caller's TMPDIR is as much the environment as the planner)
  std::optional<detail::TemporaryDirectory> work_dir;
  try {
    work_dir.emplace("foon-fd-");
    write_file(work_dir->path() / "domain.pddl", domain_pddl);
    write_file(work_dir->path() / "problem.pddl", problem_pddl);
  } catch (const IoError& e) {
    PlanResult r;
    r.status = PlanStatus::PlannerError;
    r.message = std::string("cannot prepare the planner's working directory: ") + e.what();
    return finish(std::move(r));
  }
  const detail::TemporaryDirectory& work = *work_dir;

  detail::SubprocessRequest request;
  request.argv = argv;
  request.working_directory = work.path();
  request.timeout_s = std::max(timeout_s - elapsed(), 0.001);
  request.stack_bytes = options_.stack_bytes;
  const detail::SubprocessResult run = detail::run_subprocess(request);

  PlanResult result;
  result.log = run.output;
  if (options_.keep_directory) write_file(work.path() / "planner.log", result.log);
  parse_statistics(result.log, result.statistics);

  read_driver_run(result, run, argv.front(), source, timeout_s, work.path());
  if (!options_.validate_plans && domain != nullptr && problem != nullptr) {
    check_plan_steps(result, *domain, *problem);
  } else if (options_.validate_plans && result.solved()) {
    if (domain != nullptr && problem != nullptr) {
      validate_plan_result(result, *domain, *problem);
    } else {
      result.status = PlanStatus::PlannerError;
      result.steps.clear();
      result.cost = 0.0;
      result.message =
          "Fast Downward found a plan, but it cannot be validated: foon's PDDL parser rejects "
          "the input (" +
          (parse_error != nullptr ? *parse_error : std::string("no model")) +
          "); set FastDownwardOptions::validate_plans = false to accept plans unvalidated";
    }
  }

  if (options_.keep_directory) {
    keep_files(work.path(), *options_.keep_directory);
    result.kept_directory = *options_.keep_directory;
  }
  return finish(std::move(result));
}

}  // namespace foon
