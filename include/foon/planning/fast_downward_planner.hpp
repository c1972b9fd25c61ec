// FastDownwardPlanner: Fast Downward run as a subprocess in a private
// temporary directory, with one of two backends (FastDownwardOptions::backend):
//
// * Sas (default): foon grounds the task itself (foon/pddl/grounder.hpp),
//   writes it as output.sas (foon/pddl/sas_writer.hpp) and runs the search
//   binary `downward` on it (stdin), as the driver would after translating.
//   No Python, no translator: a call costs the search plus a few milliseconds.
//   A task the grounder proves unsolvable is Unsolvable without running the
//   search, and so is one that foon's pair-reachability check (h^2,
//   foon/pddl/pair_reachability.hpp: two atoms that exclude each other, such
//   as the one hand holding two items) proves unsolvable: a search would
//   have to exhaust the state space to say so, which can take hours. An
//   alias is turned into the search arguments the driver would pass
//   (foon/planning/fast_downward_aliases.hpp); portfolios need the driver,
//   so on this backend they are a PlannerError saying so.
// * Pddl: the driver (`fast-downward.py`) with Fast Downward's own
//   translator, run on domain.pddl and problem.pddl. The reference backend
//   (test/planning/backend_equivalence_test.cpp checks that both agree).
//
// Location of the driver, first found wins: FastDownwardOptions::driver, the
// environment variable FOON_FAST_DOWNWARD, the location baked in at build time
// (the project's third_party/fast-downward set-up). The driver may be the
// `fast-downward.py` script (run with the Python of the virtual environment it
// lives in, else `python3`) or any executable taking the driver's arguments.
// Location of the search binary (Sas backend), first found wins:
// FastDownwardOptions::search_binary; next to FastDownwardOptions::driver when
// that is set (<driver dir>/builds/release/bin/downward); the environment
// variable FOON_DOWNWARD; next to the driver found as above.
//
// The call enforces a wall-clock timeout (timeout_s, or the shorter limit of a
// solve_within() call; foon's grounding included) by
// killing the whole process group, reaps the child (no zombies), and removes
// its temporary directory unless `keep_directory` is set. Exit codes follow
// Fast Downward's bands: 0-9 plan, 10-19 no plan (proven unsolvable), 20-29
// resource limits, 30-39 input or critical errors.
//
// Every plan is checked before it is returned, whichever the backend. With
// validate_plans (the default) it is replayed with foon::pddl::PlanValidator;
// without, each step must still name an action of the task with fitting
// arguments (Sas: one of the ground operators; Pddl: an action of the domain
// with as many arguments as parameters, each an object or constant, when the
// call has the model: solve(), or solve_text() that parsed it). A plan that
// fails is a PlannerError (foon plan: exit 3) carrying the reason.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "foon/pddl/grounder.hpp"
#include "foon/pddl/pair_reachability.hpp"
#include "foon/planning/planner.hpp"

namespace foon {

namespace detail {
class SearchAhead;
}

/// Default of FastDownwardOptions::validate_plans: on in every build (a
/// replay costs far less than the search that found the plan).
inline constexpr bool kValidatePlansByDefault = true;

/// Default of FastDownwardOptions::prune_irrelevant: on (most of a micro
/// task's pours and sprinkles cannot matter for a pick-and-place goal).
inline constexpr bool kPruneIrrelevantByDefault = true;

struct FastDownwardOptions {
  enum class Backend {
    Sas,   ///< foon's grounder and SAS writer, then the search binary `downward`
    Pddl,  ///< the driver fast-downward.py with Fast Downward's translator
  };

  /// Path of the driver; empty = FOON_FAST_DOWNWARD, then the built-in default.
  std::filesystem::path driver;
  /// Search configuration passed as `--search` (ignored when `alias` is set).
  std::string search = "astar(lmcut())";
  /// Driver alias (`--alias lama-first`); empty = use `search`.
  std::string alias;
  /// Wall-clock limit of the whole call in seconds (> 0).
  double timeout_s = 300.0;
  /// When set, the call's domain.pddl, problem.pddl, sas_plan and
  /// planner.log (and output.sas with the Sas backend) are kept in this
  /// directory (created if needed).
  std::optional<std::filesystem::path> keep_directory;
  /// Which way the task reaches the search (see above).
  Backend backend = Backend::Sas;
  /// Path of the search binary `downward` (Sas backend); empty = see above.
  std::filesystem::path search_binary;
  /// Validate every plan with foon::pddl::PlanValidator (invalid: PlannerError);
  /// off, only the steps' names and arguments are checked (see above).
  bool validate_plans = kValidatePlansByDefault;
  /// Limits of the grounder (Sas backend); its time limit is at most what is
  /// left of timeout_s.
  pddl::GrounderOptions grounder;
  /// Limits of the pair-reachability check run before the search (Sas
  /// backend; max_atoms = 0 turns it off); its time limit is at most what is
  /// left of the call's.
  pddl::PairReachabilityOptions pair_check;
  /// Leave out the atoms and actions that cannot matter for the goal before
  /// the search (Sas backend; foon/pddl/relevance.hpp): the same plans
  /// exist, with the same optimal cost, and the search reads a smaller task.
  bool prune_irrelevant = kPruneIrrelevantByDefault;
  /// Sas backend: keep the next call's search process started, waiting for
  /// its task, so that its start-up (about 4 ms, more than a micro task's
  /// search) overlaps other work: one is started with the planner and one
  /// after each call whose search answered. A waiting process
  /// is used only by a call that would start the same search the same way in
  /// the same environment (else it is stopped and the call starts its own);
  /// after a search that crashed or ran out of time none waits; the
  /// planner's destructor stops it. Off, no process outlives a call.
  bool start_search_ahead = false;
  /// Stack size, in bytes, that Fast Downward's processes are given (raised up
  /// to the hard limit; 0 = inherit this process's). Its search builds the
  /// successor generator recursively, one level per precondition: the 8 MiB
  /// default stack ends at about 30,000 preconditions in one operator.
  /// 0 or at least 1 MiB (FastDownwardPlanner's constructor checks).
  std::size_t stack_bytes = std::size_t{1} << 30;
  /// Told of the outcome of every solve() and solve_text() call, before it is
  /// returned (e.g. so that a caller that sees only a summary, like a trial,
  /// can tell a planner failure from "no plan"); may be empty.
  std::function<void(const PlanResult&)> on_result;
};

/// "sas", "pddl".
std::string_view to_string(FastDownwardOptions::Backend backend);
/// The backend named "sas" or "pddl" (case-sensitive); none for anything else.
std::optional<FastDownwardOptions::Backend> parse_backend(std::string_view name);

class FastDownwardPlanner : public Planner {
 public:
  explicit FastDownwardPlanner(FastDownwardOptions options = {});

  /// Plans for PDDL texts. The Sas backend (and validation) first reads them
  /// with foon's parser: text it rejects is InputRejected with the parser's
  /// "domain.pddl:LINE:COLUMN: ..." message.
  PlanResult solve_text(const std::string& domain_pddl, const std::string& problem_pddl) override;
  /// Plans for a model; the Sas backend grounds it directly, the Pddl backend
  /// writes it with foon::pddl::write_domain / write_problem.
  PlanResult solve(const pddl::Domain& domain, const pddl::Problem& problem) override;
  /// solve() within min(time_limit_s, options().timeout_s) seconds.
  PlanResult solve_within(const pddl::Domain& domain, const pddl::Problem& problem,
                          double time_limit_s) override;
  std::string name() const override { return "fast-downward"; }

  const FastDownwardOptions& options() const { return options_; }

  /// The driver this planner will run (resolution order above), possibly not existing.
  std::filesystem::path resolved_driver() const;

  /// The search binary the Sas backend will run (resolution order above),
  /// possibly not existing.
  std::filesystem::path resolved_search_binary() const;

  /// The default driver: installed_driver() when there is one, else the
  /// location baked in at build time ("" when none was configured).
  static std::filesystem::path built_in_driver();

  /// The copy that `cmake --install` puts beside the program with
  /// -DFOON_INSTALL_FAST_DOWNWARD=ON: <prefix>/<libdir>/foon/fast-downward/venv/...
  /// /fast-downward.py, where <prefix> is the parent of the running
  /// executable's folder (so a moved install keeps finding it); "" when absent.
  static std::filesystem::path installed_driver();

  /// The search binary that belongs to a driver: <driver dir>/builds/release/bin/downward.
  static std::filesystem::path search_binary_for_driver(const std::filesystem::path& driver);

 private:
  /// Starts the search that waits for the next call (start_search_ahead).
  void start_search_ahead_now();
  PlanResult solve_text_unreported(const std::string& domain_pddl, const std::string& problem_pddl);
  PlanResult solve_model(const pddl::Domain& domain, const pddl::Problem& problem,
                         double timeout_s);
  PlanResult solve_with_driver(const std::string& domain_pddl, const std::string& problem_pddl,
                               const pddl::Domain* domain, const pddl::Problem* problem,
                               const std::string* parse_error, double timeout_s);
  PlanResult solve_with_search_binary(const pddl::Domain* domain, const pddl::Problem* problem,
                                      const std::string* parse_error,
                                      const std::string* domain_text,
                                      const std::string* problem_text, double timeout_s);

  FastDownwardOptions options_;
  /// The search started ahead (start_search_ahead); shared by copies.
  std::shared_ptr<detail::SearchAhead> ahead_;
};

}  // namespace foon
