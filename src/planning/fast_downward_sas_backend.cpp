// FastDownwardPlanner's sas backend: one call = foon's grounder on the model,
// the task written as output.sas in a private directory, and the search
// binary run there as
//   <downward> <search arguments> --internal-plan-file sas_plan < output.sas
// exactly as the driver runs it after its translator. The search arguments
// are `--search S`, or those of an alias (fast_downward_aliases.hpp). Before
// the task is written, the atoms and actions irrelevant to the goal are left
// out (foon/pddl/relevance.hpp). With start_search_ahead the search is the
// one started ahead (with the planner, or after the previous call;
// search_ahead.hpp), in its own
// directory, given the task on stdin through a socket; output.sas is then
// written only to be kept.
//
// Exit codes of the search binary and what they become (same wording as the
// driver backend, so that both read alike):
//   0       plan found                      -> Solved (PlannerError if no plan file)
//   11      proven unsolvable               -> Unsolvable
//   12      search incomplete, no plan      -> Unsolvable (message says so)
//   13      no plan within the cost bound   -> Unsolvable
//   22-24   out of memory / time            -> PlannerError naming the limit
//   32-34   critical error, input error (a bad search string; "Error reading
//           task" would be a bug of foon's SAS writer), unsupported -> PlannerError
//   other / killed by a signal              -> PlannerError
// The plan's steps are the operators' names ("(pick a b)"); the goal action
// of an or/exists goal (ground_task.hpp) is no PDDL step and is dropped, also
// from the sas_plan files, which are rewritten as plans of the PDDL task.
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <optional>
#include <string>
#include <system_error>
#include <unordered_set>
#include <vector>

#include "foon/error.hpp"
#include "foon/pddl/grounder.hpp"
#include "foon/pddl/pair_reachability.hpp"
#include "foon/pddl/relevance.hpp"
#include "foon/pddl/sas_writer.hpp"
#include "foon/pddl/writer.hpp"
#include "foon/planning/fast_downward_aliases.hpp"
#include "foon/planning/fast_downward_planner.hpp"
#include "planning/fast_downward_run.hpp"
#include "planning/search_ahead.hpp"
#include "planning/subprocess.hpp"

namespace foon {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using namespace detail;

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

/// Where resolved_search_binary() got its answer, for messages.
std::string search_binary_source(const FastDownwardOptions& options) {
  if (!options.search_binary.empty()) return "FastDownwardOptions::search_binary";
  if (!options.driver.empty()) return "next to the driver given in FastDownwardOptions::driver";
  const char* env = std::getenv("FOON_DOWNWARD");
  if (env != nullptr && *env != '\0') return "FOON_DOWNWARD";
  const char* driver_env = std::getenv("FOON_FAST_DOWNWARD");
  if (driver_env != nullptr && *driver_env != '\0')
    return "next to the driver given in FOON_FAST_DOWNWARD";
  return "next to the built-in driver";
}

constexpr const char* kSearchBinaryHint =
    " Point FOON_DOWNWARD (or FastDownwardOptions::search_binary) at Fast Downward's search binary "
    "`downward` (.../up_fast_downward/downward/builds/release/bin/downward), or use the pddl "
    "backend";

/// Steps of a sas_plan of the ground task as PDDL steps: goal actions dropped,
/// every other step checked against the task's operators.
struct MappedPlan {
  std::vector<pddl::PlanStep> steps;
  std::string error;
};

MappedPlan map_plan(const pddl::Plan& plan, const std::unordered_set<std::string>& operators,
                    const std::string& file_name) {
  MappedPlan out;
  for (std::size_t i = 0; i < plan.steps.size(); ++i) {
    const pddl::PlanStep& s = plan.steps[i];
    if (s.action == pddl::kGoalActionName) {
      if (i + 1 != plan.steps.size()) {
        out.error = file_name + ": the goal action is step " + std::to_string(i + 1) + " of " +
                    std::to_string(plan.steps.size()) + ", not the last one";
        return out;
      }
      continue;
    }
    if (operators.count(s.text()) == 0) {
      out.error = file_name + ": step " + std::to_string(i + 1) + " " + s.text() +
                  " is no operator of the task";
      return out;
    }
    out.steps.push_back(s);
  }
  return out;
}

std::string plan_text(const std::vector<pddl::PlanStep>& steps) {
  std::string out;
  for (const pddl::PlanStep& s : steps) out += s.text() + "\n";
  return out + "; cost = " + std::to_string(steps.size()) + " (unit cost)\n";
}

void interpret_search_exit(PlanResult& result, int code, const fs::path& work_dir,
                           const std::unordered_set<std::string>& operators) {
  const std::string& log = result.log;
  if (code >= 0 && code <= 3) {
    PlanFile file = read_last_plan(work_dir);
    if (!file.found) {
      result.status = PlanStatus::PlannerError;
      result.message = with_lines("Fast Downward's search exited with " + code_text(code) +
                                      " (plan found) but wrote no sas_plan file",
                                  last_lines(log, 10));
      return;
    }
    if (!file.plan) {
      result.status = PlanStatus::PlannerError;
      result.message = file.error;
      return;
    }
    MappedPlan mapped = map_plan(*file.plan, operators, file.name);
    if (!mapped.error.empty()) {
      result.status = PlanStatus::PlannerError;
      result.message =
          "Fast Downward's search wrote a plan that does not fit the task: " + mapped.error;
      return;
    }
    result.status = PlanStatus::Solved;
    result.steps = std::move(mapped.steps);
    result.cost = static_cast<double>(result.steps.size());  // unit costs
    result.message.clear();
    // Every plan file becomes a plan of the PDDL task (goal actions dropped).
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(work_dir, ec)) {
      long number = 0;
      if (!is_plan_file_name(e.path().filename().string(), number)) continue;
      const std::optional<std::string> text = read_file(e.path());
      if (!text) continue;
      try {
        const MappedPlan m = map_plan(pddl::parse_sas_plan(*text, e.path().filename().string()),
                                      operators, e.path().filename().string());
        if (m.error.empty()) write_file(e.path(), plan_text(m.steps));
      } catch (const Error&) {
        // left as the search wrote it
      }
    }
    return;
  }
  if (classify_no_plan_exit_code(code, result)) return;
  result.status = PlanStatus::PlannerError;
  if (code >= 30 && code <= 39) {
    std::string what = "Fast Downward failed (" + code_text(code) + ")";
    if (log.find("Error reading task") != std::string::npos) {
      what +=
          "; the search rejected foon's output.sas, which is a bug in foon's SAS writer (please "
          "report it "
          "with the files kept by FastDownwardOptions::keep_directory)";
    } else if (code == 34) {
      what += "; the search configuration does not support a feature of the task";
    } else if (code == 33) {
      what += "; check the search configuration";
    }
    result.message = with_lines(what, error_lines(log, "", ""));
    return;
  }
  result.message =
      with_lines("Fast Downward's search failed with unexpected exit code " + std::to_string(code),
                 last_lines(log, 10));
}

/// The search binary to run, or the result that says why there is none.
std::optional<PlanResult> search_binary_missing(const fs::path& configured,
                                                const std::string& source, fs::path& binary) {
  if (configured.empty()) {
    return planner_missing(
        "Fast Downward's search binary is not configured (no "
        "FastDownwardOptions::search_binary, no driver, no FOON_DOWNWARD)." +
        std::string(kSearchBinaryHint));
  }
  std::error_code ec;
  binary = fs::absolute(configured, ec);
  if (ec || !fs::exists(binary, ec)) {
    return planner_missing("Fast Downward's search binary '" + configured.string() + "' (" +
                           source + ") does not exist." + kSearchBinaryHint);
  }
  if (!fs::is_regular_file(binary, ec)) {
    return planner_missing("Fast Downward's search binary '" + configured.string() + "' (" +
                           source + ") is not a file." + kSearchBinaryHint);
  }
  if (::access(binary.c_str(), X_OK) != 0) {
    return planner_missing("Fast Downward's search binary '" + configured.string() + "' (" +
                           source + ") is not executable." + kSearchBinaryHint);
  }
  return std::nullopt;
}

/// The search's arguments from the alias or the search string; nullopt and
/// `why` for an alias the sas backend cannot run.
std::optional<std::vector<std::string>> search_arguments(const FastDownwardOptions& options,
                                                         std::string& why) {
  if (options.alias.empty()) return std::vector<std::string>{"--search", options.search};
  std::optional<std::vector<std::string>> args = fast_downward_alias_arguments(options.alias);
  if (args) return args;
  if (is_fast_downward_portfolio(options.alias)) {
    why = "alias '" + options.alias +
          "' is a portfolio of Fast Downward's driver, which the sas backend does not run; "
          "use the pddl backend (FastDownwardOptions::backend = Pddl, `foon plan --backend "
          "pddl`), or one of the aliases " +
          joined(fast_downward_alias_names());
  } else {
    why = "unknown alias: '" + options.alias +
          "' (aliases: " + joined(fast_downward_alias_names()) +
          "; portfolios, pddl "
          "backend only: " +
          joined(fast_downward_portfolio_names()) + ")";
  }
  return std::nullopt;
}

/// The search's command line: the binary, its search arguments, the plan file.
std::vector<std::string> search_argv(const fs::path& binary,
                                     const std::vector<std::string>& search_args) {
  std::vector<std::string> argv{binary.string()};
  argv.insert(argv.end(), search_args.begin(), search_args.end());
  argv.insert(argv.end(), {"--internal-plan-file", "sas_plan"});
  return argv;
}

/// Runs the search binary on the task within `time_left_s` and reads its
/// outcome into `result`: the spare search started ahead when there is one
/// (given `sas` on stdin), else a new process reading work/output.sas.
void run_search_binary(PlanResult& result, const fs::path& binary, const std::string& source,
                       const std::vector<std::string>& argv, const fs::path& work,
                       SpareSearch* spare, std::string sas, const FastDownwardOptions& options,
                       double timeout_s, double time_left_s,
                       const std::unordered_set<std::string>& operators) {
  const double limit_s = std::max(time_left_s, 0.001);
  SubprocessResult run;
  if (spare != nullptr) {
    run = spare->process->finish(std::move(sas), limit_s);
  } else {
    SubprocessRequest request;
    request.argv = argv;
    request.working_directory = work;
    request.stdin_path = work / "output.sas";
    request.timeout_s = limit_s;
    request.stack_bytes = options.stack_bytes;
    run = run_subprocess(request);
  }
  result.log = run.output;
  parse_statistics(result.log, result.statistics);

  switch (run.end) {
    case SubprocessResult::End::SpawnFailed: {
      const std::string log = std::move(result.log);
      if (run.error_step == "exec" &&
          (run.error == ENOENT || run.error == EACCES || run.error == ENOEXEC ||
           run.error == ENOTDIR || run.error == ELOOP)) {
        result =
            planner_missing("cannot execute Fast Downward's search binary '" + binary.string() +
                            "' (" + source + "): " + std::strerror(run.error));
      } else {
        result.status = PlanStatus::PlannerError;
        result.message = "cannot start Fast Downward's search ('" + binary.string() +
                         "'): " + run.error_step + " failed: " + std::strerror(run.error);
      }
      result.log = log;
      break;
    }
    case SubprocessResult::End::TimedOut:
      result.status = PlanStatus::Timeout;
      result.message = "Fast Downward did not finish within the time limit of " +
                       format_seconds(timeout_s) + " s and was killed";
      break;
    case SubprocessResult::End::Signaled:
      result.status = PlanStatus::PlannerError;
      result.message = "Fast Downward's search crashed with " + signal_text(run.signal);
      break;
    case SubprocessResult::End::StatusLost:
      result.status = PlanStatus::PlannerError;
      result.message =
          "the exit status of Fast Downward could not be read (is SIGCHLD ignored in this "
          "process?)";
      break;
    case SubprocessResult::End::Exited:
      result.statistics.exit_code = run.exit_code;
      interpret_search_exit(result, run.exit_code, work, operators);
      break;
  }
}

}  // namespace

void FastDownwardPlanner::start_search_ahead_now() {
  if (!ahead_ || options_.backend != FastDownwardOptions::Backend::Sas) return;
  fs::path binary;
  if (search_binary_missing(resolved_search_binary(), search_binary_source(options_), binary))
    return;  // the call will say what is missing
  std::string why;
  const std::optional<std::vector<std::string>> args = search_arguments(options_, why);
  if (!args) return;
  SubprocessRequest request;
  request.argv = search_argv(binary, *args);
  request.stack_bytes = options_.stack_bytes;
  ahead_->start(std::move(request));
}

PlanResult FastDownwardPlanner::solve_with_search_binary(
    const pddl::Domain* domain, const pddl::Problem* problem, const std::string* parse_error,
    const std::string* domain_text, const std::string* problem_text, double timeout_s) {
  const auto start = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  auto finish = [&](PlanResult r) {
    r.wall_time_s = elapsed();
    return r;
  };
  auto failure = [&](PlanStatus status, std::string message) {
    PlanResult r;
    r.status = status;
    r.message = std::move(message);
    return finish(std::move(r));
  };

  // ---- the search binary
  const std::string source = search_binary_source(options_);
  fs::path binary;
  if (std::optional<PlanResult> missing =
          search_binary_missing(resolved_search_binary(), source, binary))
    return finish(std::move(*missing));

  // ---- the search arguments
  std::string args_problem;
  std::optional<std::vector<std::string>> args = search_arguments(options_, args_problem);
  if (!args) return failure(PlanStatus::PlannerError, args_problem);
  const std::vector<std::string>& search_args = *args;

  // ---- the task
  if (parse_error != nullptr || domain == nullptr || problem == nullptr) {
    return failure(PlanStatus::InputRejected,
                   "foon's PDDL parser rejected the input: " +
                       (parse_error ? *parse_error : std::string("no model")));
  }
  pddl::GroundTask task;
  try {
    pddl::GrounderOptions limits = options_.grounder;
    const double left = timeout_s - elapsed();
    if (!(limits.max_time_s > 0) || limits.max_time_s > left)
      limits.max_time_s = std::max(left, 1e-3);
    task = pddl::ground(*domain, *problem, limits);
  } catch (const pddl::GroundingTimeout& e) {
    return failure(PlanStatus::Timeout, "foon's grounder did not finish within the time limit of " +
                                            format_seconds(timeout_s) + " s (" + e.what() + ")");
  } catch (const pddl::GroundingLimitExceeded& e) {
    return failure(PlanStatus::TaskTooLarge,
                   std::string("the task is too large for foon's grounder: ") + e.what());
  } catch (const InputError& e) {
    return failure(PlanStatus::InputRejected,
                   std::string("foon's grounder rejected the task: ") + e.what());
  }
  if (options_.prune_irrelevant) pddl::prune_irrelevant(task);
  std::string sas = pddl::write_sas(task);
  std::unordered_set<std::string> operators;
  operators.reserve(task.actions.size());
  for (const pddl::GroundAction& a : task.actions) operators.insert(a.text());

  PlanResult result;
  result.statistics.ground_atoms = static_cast<std::int64_t>(task.atoms.size());
  result.statistics.ground_actions = static_cast<std::int64_t>(task.actions.size());

  std::optional<pddl::PairReachability> pairs;
  if (task.solvable && options_.pair_check.max_atoms > 0) {
    pddl::PairReachabilityOptions limits = options_.pair_check;
    const double left = std::max(timeout_s - elapsed(), 1e-3);
    if (!(limits.max_time_s > 0) || limits.max_time_s > left) limits.max_time_s = left;
    pairs = pddl::check_pair_reachability(task, limits);
  }
  const bool search =
      task.solvable && !(pairs && pairs->verdict == pddl::PairReachability::Verdict::Unsolvable);

  // The search's folder: the spare's when one waits (it writes sas_plan
  // there), else a new one with output.sas for its stdin.
  const std::vector<std::string> argv = search_argv(binary, search_args);
  std::unique_ptr<SpareSearch> spare;
  if (search && options_.start_search_ahead && ahead_) spare = ahead_->take(argv);
  std::optional<TemporaryDirectory> own_dir;
  fs::path work;
  try {
    if (spare == nullptr) own_dir.emplace("foon-fd-");
    work = spare ? spare->directory->path() : own_dir->path();
    if (spare == nullptr || options_.keep_directory) write_file(work / "output.sas", sas);
    if (options_.keep_directory) {
      write_file(work / "domain.pddl", domain_text ? *domain_text : pddl::write_domain(*domain));
      write_file(work / "problem.pddl",
                 problem_text ? *problem_text : pddl::write_problem(*problem));
    }
  } catch (const IoError& e) {
    return failure(PlanStatus::PlannerError,
                   std::string("cannot prepare the planner's working directory: ") + e.what());
  }
  result.statistics.translate_time_s = elapsed();

  if (!task.solvable) {
    result.status = PlanStatus::Unsolvable;
    result.message = "foon's grounder proved the task unsolvable: " + task.unsolvable_reason;
    result.log = result.message + "\n";
  } else if (!search) {
    result.status = PlanStatus::Unsolvable;
    result.message = "foon's pair-reachability check proved the task unsolvable: " + pairs->reason;
    result.log = result.message + "\n";
  } else {
    run_search_binary(result, binary, source, argv, work, spare.get(), std::move(sas), options_,
                      timeout_s, timeout_s - elapsed(), operators);
    if (options_.validate_plans) validate_plan_result(result, *domain, *problem);
  }

  if (options_.keep_directory) {
    write_file(work / "planner.log", result.log);
    keep_files(work, *options_.keep_directory);
    result.kept_directory = *options_.keep_directory;
  }
  // The next call's search starts now, after one that answered: started
  // while this one searched, it took a core from it (measured slower). After
  // a search that crashed or ran out of time none waits: the next call starts
  // its own, so a failure is not repeated unasked.
  if (search && ahead_) {
    if (result.status == PlanStatus::Solved || result.status == PlanStatus::Unsolvable) {
      SubprocessRequest next;
      next.argv = argv;
      next.stack_bytes = options_.stack_bytes;
      ahead_->start(std::move(next));
    } else {
      ahead_->stop();
    }
  }
  return finish(std::move(result));
}

}  // namespace foon
