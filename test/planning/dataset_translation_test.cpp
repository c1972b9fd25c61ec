// Macro translation of the public FOON dataset (FOON_DATASET_DIR): every file
// translates into PDDL that Fast Downward accepts, and every file whose units
// apply one after another in file order is solved.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "foon/error.hpp"
#include "foon/graph/foon_reader.hpp"
#include "foon/pddl/writer.hpp"
#include "foon/planning/fast_downward_planner.hpp"
#include "foon/planning/macro_translator.hpp"

namespace {

namespace fs = std::filesystem;
using foon::pddl::Atom;

std::vector<Atom> conjunction_atoms(const foon::pddl::Condition& c) {
  if (c.kind == foon::pddl::Condition::Kind::Atom) return {c.atom};
  std::vector<Atom> out;
  for (const auto& child : c.children) out.push_back(child.atom);
  return out;
}

// Simulates the operators in file order from :init. Returns "" when every
// unit applies and the goal holds at the end, else why not: the first unit
// that does not apply, its missing preconditions and for each the unit that
// last deleted it, or the later unit that first makes it.
std::string sequential_failure(const foon::MacroTranslation& t) {
  const auto& actions = t.domain.actions;
  std::set<Atom> state(t.problem.init.begin(), t.problem.init.end());
  auto cause = [&](const Atom& atom, std::size_t failing) -> std::string {
    for (std::size_t j = failing; j-- > 0;)
      if (std::find(actions[j].del.begin(), actions[j].del.end(), atom) != actions[j].del.end())
        return "deleted by " + actions[j].name;
    for (std::size_t j = failing + 1; j < actions.size(); ++j)
      if (std::find(actions[j].add.begin(), actions[j].add.end(), atom) != actions[j].add.end())
        return "first made by later " + actions[j].name;
    return "never made";
  };
  for (std::size_t i = 0; i < actions.size(); ++i) {
    const auto& action = actions[i];
    std::vector<Atom> missing;
    for (const auto& p : conjunction_atoms(action.precondition))
      if (!state.count(p)) missing.push_back(p);
    if (!missing.empty()) {
      std::string why =
          "unit " + std::to_string(t.operator_units[i]) + " (" + action.name + ") needs";
      for (std::size_t k = 0; k < missing.size() && k < 3; ++k)
        why += " " + foon::pddl::write_atom(missing[k]) + " {" + cause(missing[k], i) + "}";
      if (missing.size() > 3) why += " ... (" + std::to_string(missing.size()) + " missing)";
      return why;
    }
    for (const auto& d : action.del) state.erase(d);
    for (const auto& a : action.add) state.insert(a);
  }
  for (const auto& g : conjunction_atoms(t.problem.goal))
    if (!state.count(g)) return "goal " + foon::pddl::write_atom(g) + " not reached";
  return "";
}

struct FileOutcome {
  std::string file;
  bool translated = false;
  std::string error;                 // translation error
  std::string sequential;            // "" when applicable in order
  std::vector<std::string> skipped;  // malformed units left out by the reader
  foon::PlanResult result;
};

TEST(DatasetTranslation, EveryFileIsAcceptedAndSequentialFilesAreSolved) {
  const char* dir = std::getenv("FOON_DATASET_DIR");
  if (!dir || !*dir) GTEST_SKIP() << "FOON_DATASET_DIR not set";
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().extension() == ".txt") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  ASSERT_FALSE(files.empty()) << "no .txt files in " << dir;

  std::vector<FileOutcome> outcomes(files.size());
  std::atomic<std::size_t> next{0};
  auto worker = [&]() {
    for (std::size_t i = next++; i < files.size(); i = next++) {
      FileOutcome& o = outcomes[i];
      o.file = files[i].filename().string();
      foon::MacroTranslation t;
      try {
        // The dataset has two malformed units (one without 'M', one without
        // outputs): read leniently, leaving them out.
        foon::ReadOptions read_options;
        read_options.skip_invalid_units = true;
        std::vector<foon::ParseError> skipped;
        t = foon::MacroTranslator().translate(
            foon::read_foon_file(files[i], read_options, &skipped));
        for (const auto& e : skipped) o.skipped.push_back(e.what());
        o.translated = true;
      } catch (const foon::Error& e) {
        o.error = e.what();
        continue;
      }
      o.sequential = sequential_failure(t);
      foon::FastDownwardOptions options;
      options.search = "eager_greedy([ff()])";
      options.timeout_s = 30;
      options.validate_plans = true;
      foon::FastDownwardPlanner planner(options);
      o.result = planner.solve(t.domain, t.problem);
    }
  };
  const unsigned threads = std::max(1u, std::min(2u, std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (unsigned k = 0; k < threads; ++k) pool.emplace_back(worker);
  for (auto& th : pool) th.join();

  std::size_t accepted = 0, sequential = 0, sequential_solved = 0, solved = 0;
  std::vector<std::string> not_sequential;
  for (const auto& o : outcomes)
    for (const auto& e : o.skipped) std::cout << "[ dataset  ] unit left out: " << e << "\n";
  for (const auto& o : outcomes) {
    SCOPED_TRACE(o.file);
    EXPECT_TRUE(o.translated) << o.error;
    if (!o.translated) {
      not_sequential.push_back(o.file + ": not translated: " + o.error);
      continue;
    }
    const auto status = o.result.status;
    EXPECT_NE(status, foon::PlanStatus::InputRejected) << o.result.message << "\n" << o.result.log;
    EXPECT_NE(status, foon::PlanStatus::PlannerError) << o.result.message << "\n" << o.result.log;
    EXPECT_NE(status, foon::PlanStatus::PlannerMissing) << o.result.message;
    if (status != foon::PlanStatus::InputRejected && status != foon::PlanStatus::PlannerError &&
        status != foon::PlanStatus::PlannerMissing)
      ++accepted;
    if (status == foon::PlanStatus::Solved) ++solved;
    if (o.sequential.empty()) {
      ++sequential;
      EXPECT_EQ(status, foon::PlanStatus::Solved)
          << "applies in file order but was not solved: " << o.result.message;
      if (status == foon::PlanStatus::Solved) ++sequential_solved;
    } else {
      not_sequential.push_back(o.file + ": " + o.sequential +
                               " [planner: " + std::string(foon::to_string(status)) + "]");
    }
  }
  std::cout << "[ dataset  ] " << files.size() << " files: " << accepted
            << " accepted by Fast Downward, " << sequential << " apply in file order, "
            << sequential_solved << " of those solved (" << solved << " solved in all)\n";
  // A few reasons by default; all of them with FOON_DATASET_VERBOSE set.
  const std::size_t shown = std::getenv("FOON_DATASET_VERBOSE") ? not_sequential.size() : 8;
  for (std::size_t k = 0; k < not_sequential.size() && k < shown; ++k)
    std::cout << "[ dataset  ] not in order: " << not_sequential[k] << "\n";
  EXPECT_EQ(accepted, files.size());
  EXPECT_EQ(sequential_solved, sequential);
}

}  // namespace
