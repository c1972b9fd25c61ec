// foon_exec's TrialRecorder (apps/foon_exec/trial_recorder.hpp) told of a run
// that fails, repairs and re-plans: what trial.json and the step files say.
#include "trial_recorder.hpp"
#include "support/run_program.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

using foon::test::slurp;

foon::pddl::PlanStep step(const std::string& action, std::vector<std::string> args = {}) {
  return foon::pddl::PlanStep{action, std::move(args)};
}

class TrialRecorderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("trial_recorder_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(TrialRecorderTest, AFailedStepAfterAMacroRepair) {
  foon_exec::TrialRecorder recorder(dir_ / "trial_4", "bloody_mary", "symbolic", 4);
  const foon::PredicateSet start{{"on", {"cell_0_1", "cup"}}, {"in", {"hand", "air"}}};
  const foon::PredicateSet held{{"on", {"cell_0_1", "air"}}, {"in", {"hand", "cup"}}};
  recorder.on_macro_plan({step("pour_a"), step("pour_b")}, 0.1, 0);
  recorder.on_step_start(0, step("pour_a"), start);
  recorder.on_step_end(0, held, true);
  recorder.on_step_start(1, step("pour_b"), held);
  recorder.on_step_end(1, held, false);
  // The macro level plans again from step 2: the failed attempt is replaced.
  recorder.on_macro_plan({step("pour_c")}, 0.1, 1);
  recorder.on_step_start(1, step("pour_c"), held);
  recorder.on_step_end(1, start, false);

  foon::sim::SymbolicTrial trial;
  trial.seed = 4;
  trial.failure =
      "macro step 2 (pour_c), micro action (pick-from-cell cup cell_0_1): IK unreachable";
  trial.failure_reason = "micro action (pick-from-cell cup cell_0_1): IK unreachable";
  trial.failure_kind = "ik-unreachable";
  trial.failed_step = 1;
  trial.failed_macro_action = "pour_c";
  trial.macro_plan = {step("pour_a"), step("pour_c")};
  trial.macro_planning_s = 0.2;
  foon::MacroStepRecord first;
  first.index = 0;
  first.macro_action = "pour_a";
  first.micro_plan = {step("pick-from-cell", {"cup", "cell_0_1"})};
  first.planning_s = 0.05;
  foon::MacroStepRecord second = first;
  second.index = 1;
  second.macro_action = "pour_c";
  // The pick found no motion: its search's rejected candidates are kept.
  foon::SkillResult unreachable(foon::SkillFailure::IkUnreachable, "IK unreachable");
  unreachable.rejected = {
      {"checked", "top grasp, yaw 0 deg", "no IK solution for the approach", ""},
      {"more-clearance", "top grasp, yaw 90 deg", "link_5 touches bottle", "bottle"}};
  foon::SkillResult played_later;
  played_later.success = true;
  played_later.strategy = "turn-about-base";
  played_later.rejected = {{"checked", "side grasp", "link_4 touches bowl", "bowl"}};
  second.actions = {{step("pick-from-cell", {"cup", "cell_0_1"}), played_later},
                    {step("pick-from-cell", {"cup", "cell_0_1"}), unreachable}};
  trial.steps = {first, second};
  foon::RepairRecord repair;
  repair.level = foon::RepairRecord::Level::Macro;
  repair.step = 1;
  repair.cause.step = 1;
  repair.cause.reason = "no micro plan";
  repair.replanned = true;
  trial.repairs = {repair};
  recorder.finish(trial);

  const fs::path dir = dir_ / "trial_4";
  const nlohmann::json doc = nlohmann::json::parse(slurp(dir / "trial.json"));
  EXPECT_EQ(doc["seed"], 4);
  EXPECT_EQ(doc["mode"], "symbolic");
  EXPECT_EQ(doc["success"], false);
  EXPECT_EQ(doc["failure"], *trial.failure);
  EXPECT_EQ(doc["failure_kind"], "ik-unreachable");
  EXPECT_EQ(doc["failed_step"], 2);
  EXPECT_EQ(doc["macro_plan"], nlohmann::json::array({"(pour_a)", "(pour_c)"}));
  ASSERT_EQ(doc["steps"].size(), 2u);
  EXPECT_EQ(doc["steps"][0]["success"], true);
  EXPECT_TRUE(doc["steps"][0]["reason"].is_null());
  EXPECT_EQ(doc["steps"][0]["micro_plan"],
            nlohmann::json::array({"(pick-from-cell cup cell_0_1)"}));
  EXPECT_EQ(doc["steps"][1]["index"], 2);
  EXPECT_EQ(doc["steps"][1]["macro_action"], "pour_c");
  EXPECT_EQ(doc["steps"][1]["success"], false);
  EXPECT_EQ(doc["steps"][1]["reason"],
            "micro action (pick-from-cell cup cell_0_1): IK unreachable");
  EXPECT_EQ(doc["steps"][0]["micro_actions"], nlohmann::json::array());
  const nlohmann::json& tried = doc["steps"][1]["micro_actions"];
  ASSERT_EQ(tried.size(), 2u);
  EXPECT_EQ(tried[0]["success"], true);
  EXPECT_EQ(tried[0]["strategy"], "turn-about-base");  // not the first strategy tried: shown
  EXPECT_EQ(tried[0]["rejected"].size(), 1u);
  EXPECT_EQ(tried[1]["action"], "(pick-from-cell cup cell_0_1)");
  EXPECT_EQ(tried[1]["success"], false);
  EXPECT_EQ(tried[1]["failure_kind"], "ik-unreachable");
  EXPECT_EQ(tried[1]["reason"], "IK unreachable");
  EXPECT_TRUE(tried[1]["strategy"].is_null());
  ASSERT_EQ(tried[1]["rejected"].size(), 2u);
  EXPECT_EQ(tried[1]["rejected"][1]["strategy"], "more-clearance");
  EXPECT_EQ(tried[1]["rejected"][1]["candidate"], "top grasp, yaw 90 deg");
  EXPECT_EQ(tried[1]["rejected"][1]["reason"], "link_5 touches bottle");
  EXPECT_EQ(tried[1]["rejected"][1]["blocking_object"], "bottle");
  EXPECT_TRUE(doc["steps"][1]["sim_s_start"].is_null());
  ASSERT_EQ(doc["repairs"].size(), 1u);
  EXPECT_EQ(doc["repairs"][0]["level"], "macro");
  EXPECT_EQ(doc["repairs"][0]["step"], 2);
  EXPECT_EQ(doc["repairs"][0]["replanned"], true);
  EXPECT_EQ(doc["repairs"][0]["cause"], "at the end of the step: no micro plan");

  EXPECT_EQ(slurp(dir / "macro_plan.txt"), "(pour_a)\n(pour_c)\n");
  EXPECT_EQ(slurp(dir / "step_1_pour_a.before.txt"), "(in hand air)\n(on cell_0_1 cup)\n");
  EXPECT_EQ(slurp(dir / "step_1_pour_a.after.txt"), "(in hand cup)\n(on cell_0_1 air)\n");
  // Both attempts at step 2 left their files; the last one's atoms are those of its end.
  EXPECT_EQ(slurp(dir / "step_2_pour_b.after.txt"), "(in hand cup)\n(on cell_0_1 air)\n");
  EXPECT_EQ(slurp(dir / "step_2_pour_c.after.txt"), "(in hand air)\n(on cell_0_1 cup)\n");
  EXPECT_FALSE(fs::exists(dir / "trajectory.csv"));
}

TEST_F(TrialRecorderTest, AFolderThatCannotBeCreatedNamesIt) {
  fs::create_directories(dir_);
  {
    std::ofstream file(dir_ / "file");
    file << "x";
  }
  try {
    foon_exec::TrialRecorder recorder(dir_ / "file" / "trial_1", "bloody_mary", "symbolic", 1);
    FAIL() << "no error";
  } catch (const foon::IoError& e) {
    EXPECT_NE(std::string(e.what()).find((dir_ / "file" / "trial_1").string()), std::string::npos)
        << e.what();
  }
}

}  // namespace
