// Example (and test): plugging a robot other than libfoon's simulated one into
// libfoon, with foon::foon alone (this file links no Bullet). docs/robots.md
// walks through it.
//
// The robot is "TableTopArm", a toy driver written the way a user would write
// one for their own arm: it keeps its own record of where things are, reports
// it in the micro vocabulary of pddl/micro_domain.pddl (foon::Perceiver),
// carries out one micro action at a time (foon::SkillExecutor) and moves by
// DMPs learned from demonstrations (foon::Demonstrator,
// foon::ActionContextLibrary). The two-level HierarchicalPlanner with the
// real Fast Downward drives it through data/recipes/bloody_mary.txt.
#include <gtest/gtest.h>

#include <cstddef>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "foon/demonstrator.hpp"
#include "foon/graph/foon_reader.hpp"
#include "foon/motion/action_context.hpp"
#include "foon/motion/dmp.hpp"
#include "foon/pddl/parser.hpp"
#include "foon/perceiver.hpp"
#include "foon/planning/fast_downward_planner.hpp"
#include "foon/planning/hierarchical_planner.hpp"
#include "foon/planning/macro_translator.hpp"
#include "foon/planning/micro_world.hpp"
#include "foon/skill_executor.hpp"

namespace {

// ---- The scene: what libfoon must be told about the table ------------------

// The robot's table: cell_<row>_<col>, 0.16 m apart, row 0 nearest the robot.
// Every cell is small except the two long ones that hold the spoon and the celery.
Eigen::Vector3d cell_position_m(int row, int col) {
  return {0.40 + 0.16 * row, -0.48 + 0.16 * col, 0.0};
}

foon::MicroItem item(const std::string& name, const std::string& type, foon::SizeClass size,
                     std::vector<std::string> contents = {}) {
  foon::MicroItem out;
  out.name = name;
  out.type = type;
  out.size = size;
  out.container = !contents.empty() || type == "drinking glass";
  out.food = type == "celery";
  out.contents = std::move(contents);  // FOON ingredient names ("tomato juice")
  foon::assign_roles_from_type(out);   // spoon -> stirrer, "* shaker" -> shaker
  return out;
}

/// The Bloody Mary mise en place as libfoon's planners see it.
foon::MicroWorld bloody_mary_world() {
  using foon::SizeClass;
  foon::MicroWorld world;
  for (int col = 0; col < 6; ++col)
    world.cells.push_back({"cell_0_" + std::to_string(col), SizeClass::Small});
  world.cells.push_back({"cell_1_0", SizeClass::Small});
  world.cells.push_back({"cell_1_1", SizeClass::Small});
  world.cells.push_back({"cell_1_2", SizeClass::Small});
  world.cells.push_back({"cell_1_3", SizeClass::Long});
  world.cells.push_back({"cell_1_4", SizeClass::Long});
  world.items = {
      item("drinking_glass", "drinking glass", SizeClass::Small),
      item("bottle_vodka", "bottle", SizeClass::Small, {"vodka"}),
      item("cup_ice", "cup", SizeClass::Small, {"ice"}),
      item("can_tomato_juice", "can", SizeClass::Small, {"tomato juice"}),
      item("cup_worcestershire_sauce", "cup", SizeClass::Small, {"worcestershire sauce"}),
      item("cup_lemon_juice", "cup", SizeClass::Small, {"lemon juice"}),
      item("shaker_salt", "salt shaker", SizeClass::Small, {"salt"}),
      item("shaker_black_pepper", "pepper shaker", SizeClass::Small, {"black pepper"}),
      item("spoon", "spoon", SizeClass::Long),
      item("celery", "celery", SizeClass::Long)};
  return world;
}

/// Where each item stands at the start (cell_1_2 is free).
std::map<std::string, std::string> bloody_mary_placement() {
  return {{"drinking_glass", "cell_0_0"},
          {"bottle_vodka", "cell_0_1"},
          {"cup_ice", "cell_0_2"},
          {"can_tomato_juice", "cell_0_3"},
          {"cup_worcestershire_sauce", "cell_0_4"},
          {"cup_lemon_juice", "cell_0_5"},
          {"shaker_salt", "cell_1_0"},
          {"shaker_black_pepper", "cell_1_1"},
          {"spoon", "cell_1_3"},
          {"celery", "cell_1_4"}};
}

// ---- The robot's skills ------------------------------------------------------

enum class Skill { PickFromCell, PlaceSmall, PlaceLong, Pour, Sprinkle, Stir, Insert };

/// The micro actions TableTopArm can do, with their number of arguments.
std::optional<Skill> skill_named(const std::string& name, std::size_t& arity) {
  static const std::map<std::string, std::pair<Skill, std::size_t>> skills = {
      {"pick-from-cell", {Skill::PickFromCell, 2}},
      {"place-small", {Skill::PlaceSmall, 2}},
      {"place-long", {Skill::PlaceLong, 2}},
      {"pour", {Skill::Pour, 3}},
      {"sprinkle", {Skill::Sprinkle, 3}},
      {"stir", {Skill::Stir, 2}},
      {"insert", {Skill::Insert, 2}}};
  const auto found = skills.find(name);
  if (found == skills.end()) return std::nullopt;
  arity = found->second.second;
  return found->second.first;
}

/// The object or cell a skill's motion is relative to (its target frame):
/// the item picked, the cell placed onto, the container poured, stirred or
/// inserted into.
std::string motion_target(const foon::pddl::PlanStep& action) {
  if (action.action == "pick-from-cell") return action.args.at(0);
  return action.args.at(1);
}

// ---- A teacher: straight-line demonstrations ---------------------------------

/// Demonstrates every skill as two straight vertical strokes in the target
/// frame: down from 0.20 m above the target to 0.05 m (then the gripper closes
/// for a pick, opens for a place) and back up. A person with a motion-capture
/// rig would record these instead.
class StraightLineTeacher : public foon::Demonstrator {
 public:
  std::optional<foon::Demonstration> demonstrate(const foon::pddl::PlanStep& action,
                                                 const foon::SkillContext& /*context*/,
                                                 std::string& why) override {
    std::size_t arity = 0;
    if (!skill_named(action.action, arity) || action.args.size() != arity) {
      why = "the teacher does not know " + action.text();
      return std::nullopt;
    }
    ++demonstrations_;
    foon::Demonstration demo;
    demo.target = motion_target(action);
    const bool pick = action.action == "pick-from-cell";
    const bool release = action.action.rfind("place-", 0) == 0 || action.action == "insert";
    demo.segments.push_back({"approach", stroke(0.20, 0.05),
                             pick      ? foon::GripperCommand::Close
                             : release ? foon::GripperCommand::Open
                                       : foon::GripperCommand::None,
                             0.2});
    demo.segments.push_back({"retreat", stroke(0.05, 0.20), foon::GripperCommand::None, 0.0});
    return demo;
  }
  std::size_t demonstrations() const { return demonstrations_; }

 private:
  /// A straight line along z (metres, 1 s, at rest at both ends), gripper pointing down.
  static foon::CartesianTrajectory stroke(double from_z_m, double to_z_m) {
    foon::CartesianTrajectory path;
    const Eigen::Quaterniond down(0.0, 1.0, 0.0, 0.0);  // w, x, y, z: half a turn about x
    const int n = 50;
    for (int k = 0; k <= n; ++k) {
      const double s = static_cast<double>(k) / n;
      const double blend = s * s * (3.0 - 2.0 * s);  // smooth start and stop
      path.push_back(s * 1.0, {0.0, 0.0, from_z_m + (to_z_m - from_z_m) * blend}, down);
    }
    return path;
  }
  std::size_t demonstrations_ = 0;
};

// ---- The robot ---------------------------------------------------------------

/// A one-armed table-top robot's driver. Its state is its own (where each item
/// stands, what is inside it, what the hand holds, where the tool centre point
/// is); perceive() reports it, execute_in_context() checks a skill against it,
/// moves the arm along the skill's DMPs and updates it.
class TableTopArm : public foon::Perceiver,
                    public foon::SkillExecutor,
                    public foon::ContextGeometry {
 public:
  TableTopArm(const foon::MicroWorld& world, const std::map<std::string, std::string>& placement,
              foon::ActionContextLibrary& library, foon::Demonstrator& teacher)
      : library_(library), teacher_(teacher) {
    for (const foon::MicroCell& cell : world.cells) {
      const int row = cell.name[5] - '0';
      const int col = cell.name[7] - '0';
      cells_[cell.name] = {cell.size, {row, col}, cell_position_m(row, col)};
    }
    for (const foon::MicroItem& item : world.items) {
      Thing thing;
      thing.size = item.size;
      thing.container = item.container;
      thing.shaker = item.shaker;
      thing.stirrer = item.stirrer;
      thing.cell = placement.at(item.name);
      // Ingredient names as the micro vocabulary writes them ("tomato_juice").
      for (const std::string& ingredient : item.contents)
        thing.contents.insert(foon::MacroTranslator::sanitize(ingredient));
      things_[item.name] = thing;
    }
  }

  // -- foon::Perceiver: the robot's state as micro-domain atoms.
  foon::PredicateSet perceive() override {
    foon::PredicateSet atoms;
    for (const auto& [name, cell] : cells_) {
      const std::string occupant = occupant_of(name);
      atoms.insert({"on", {name, occupant.empty() ? "air" : occupant}});
      if (!occupant.empty()) atoms.insert({"under", {occupant, name}});
    }
    for (const auto& [name, thing] : things_) {
      atoms.insert({"on", {name, "air"}});  // this robot never stacks items
      atoms.insert({"is-upright", {name}});
      bool holds_an_object = false;
      for (const std::string& inside : thing.contents) {
        atoms.insert({"in", {name, inside}});
        atoms.insert({"under", {inside, name}});
        holds_an_object = holds_an_object || things_.count(inside) > 0;
      }
      if (thing.container && !holds_an_object) atoms.insert({"in", {name, "air"}});
      if (thing.mixed) atoms.insert({"is-mixed", {name}});
    }
    atoms.insert({"in", {"hand", held_.empty() ? "air" : held_}});
    if (!held_.empty()) atoms.insert({"under", {held_, "hand"}});
    return atoms;
  }

  // -- foon::SkillExecutor: one micro action.
  foon::SkillResult execute(const foon::pddl::PlanStep& action) override {
    return execute_in_context(action, {});
  }

  foon::SkillResult execute_in_context(const foon::pddl::PlanStep& action,
                                       const foon::SkillContext& context) override {
    std::size_t arity = 0;
    const std::optional<Skill> skill = skill_named(action.action, arity);
    if (!skill) return {false, "TableTopArm has no skill " + action.action};
    if (action.args.size() != arity)
      return {false, "wrong number of arguments in " + action.text()};
    for (const std::string& name : action.args)
      if (!cells_.count(name) && !things_.count(name) && !is_ingredient(name))
        return {false, "unknown object " + name};

    // 1. Is the skill possible now? (A real driver would also check reachability.)
    const std::string& a = action.args[0];
    const std::string& b = action.args[1];
    std::string refused;
    switch (*skill) {
      case Skill::PickFromCell:
        if (!held_.empty())
          refused = "the hand holds " + held_;
        else if (!things_.count(a) || things_[a].cell != b)
          refused = a + " is not on " + b;
        break;
      case Skill::PlaceSmall:
      case Skill::PlaceLong: {
        const foon::SizeClass size =
            *skill == Skill::PlaceSmall ? foon::SizeClass::Small : foon::SizeClass::Long;
        if (held_ != a)
          refused = "the hand does not hold " + a;
        else if (!cells_.count(b) || !occupant_of(b).empty())
          refused = b + " is not a free cell";
        else if (things_[a].size != size || cells_[b].size != size)
          refused = a + " does not fit on " + b;
        break;
      }
      case Skill::Pour:
      case Skill::Sprinkle: {
        const std::string& ingredient = action.args[2];
        if (held_ != a)
          refused = "the hand does not hold " + a;
        else if (!things_[a].contents.count(ingredient))
          refused = a + " has no " + ingredient;
        else if (things_[a].shaker != (*skill == Skill::Sprinkle))
          refused = a + (things_[a].shaker ? " is a shaker" : " is not a shaker");
        else if (!things_.count(b) || !things_[b].container || things_[b].cell.empty())
          refused = b + " is not a container on the table";
        break;
      }
      case Skill::Stir:
        if (held_ != a || !things_[a].stirrer)
          refused = "the hand does not hold a spoon";
        else if (!things_.count(b) || !things_[b].container)
          refused = b + " is not a container";
        break;
      case Skill::Insert:
        if (held_ != a)
          refused = "the hand does not hold " + a;
        else if (!things_.count(b) || !things_[b].container)
          refused = b + " is not a container";
        break;
    }
    if (!refused.empty()) return {false, "precondition of " + action.text() + ": " + refused};

    // 2. Move the arm along the skill's motion.
    const foon::SkillResult moved = move(action, context);
    if (!moved) return moved;

    // 3. What the skill did.
    switch (*skill) {
      case Skill::PickFromCell:
        things_[a].cell.clear();
        held_ = a;
        break;
      case Skill::PlaceSmall:
      case Skill::PlaceLong:
        things_[a].cell = b;
        held_.clear();
        break;
      case Skill::Pour:
        things_[a].contents.erase(action.args[2]);
        things_[b].contents.insert(action.args[2]);
        break;
      case Skill::Sprinkle:  // the shaker keeps its contents
        things_[b].contents.insert(action.args[2]);
        break;
      case Skill::Stir:
        things_[b].mixed = true;
        break;
      case Skill::Insert:
        things_[b].contents.insert(a);
        held_.clear();
        break;
    }
    executed_.push_back(action);
    return {true, ""};
  }

  // -- foon::ContextGeometry: how the action-context library sees this table.
  std::string target_of(const foon::pddl::PlanStep& action) const override {
    return motion_target(action);
  }
  std::optional<foon::GridCell> cell_of(const std::string& name) const override {
    if (const auto cell = cells_.find(name); cell != cells_.end()) return cell->second.grid;
    if (const auto thing = things_.find(name);
        thing != things_.end() && !thing->second.cell.empty())
      return cells_.at(thing->second.cell).grid;
    return std::nullopt;
  }
  std::string class_of(const std::string& name) const override {
    if (const auto cell = cells_.find(name); cell != cells_.end())
      return std::string("cell-") + foon::to_string(cell->second.size);
    if (const auto thing = things_.find(name); thing != things_.end())
      return foon::to_string(thing->second.size);
    return "ingredient";
  }

  /// Every micro action carried out, in order.
  const std::vector<foon::pddl::PlanStep>& executed() const { return executed_; }
  /// The tool centre point, world frame, metres.
  const Eigen::Vector3d& tcp_m() const { return tcp_m_; }

 private:
  struct Cell {
    foon::SizeClass size = foon::SizeClass::Small;
    foon::GridCell grid;
    Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  // world frame
  };
  struct Thing {
    foon::SizeClass size = foon::SizeClass::Small;
    bool container = false;
    bool shaker = false;
    bool stirrer = false;
    std::string cell;                // the cell it stands on; empty when held or inside something
    std::set<std::string> contents;  // ingredients and items inside it
    bool mixed = false;
  };

  std::string occupant_of(const std::string& cell) const {
    for (const auto& [name, thing] : things_)
      if (thing.cell == cell) return name;
    return "";
  }
  bool is_ingredient(const std::string& name) const {
    for (const auto& [item, thing] : things_)
      if (thing.contents.count(name)) return true;
    return false;
  }
  /// The origin of a target frame (a cell, or the cell an item stands on), world frame.
  std::optional<Eigen::Vector3d> frame_of(const std::string& target) const {
    const std::optional<foon::GridCell> grid = cell_of(target);
    if (!grid) return std::nullopt;
    return cell_position_m(grid->row, grid->col);
  }

  /// The skill's motion: the action context for (previous, action, next) from
  /// the library, else demonstrated and learned; each segment's DMP is played
  /// from where the tcp is to the demonstrated goal, in the target frame.
  foon::SkillResult move(const foon::pddl::PlanStep& action, const foon::SkillContext& context) {
    const foon::ActionContext* motion = nullptr;
    if (const auto found = library_.lookup(context.previous, action, context.next, *this))
      motion = found->context;
    if (!motion) {
      std::string why;
      const std::optional<foon::Demonstration> demo = teacher_.demonstrate(action, context, why);
      if (!demo) return {false, "no motion for " + action.text() + ": " + why};
      library_.add(foon::learn_action_context(context.previous, action, context.next, *demo, *this,
                                              /*basis_count=*/15));
      motion = &library_.contexts().back();
    }
    // The stored context may come from another object (generalized match):
    // the frame is always that of this action's target.
    const std::optional<Eigen::Vector3d> frame = frame_of(target_of(action));
    if (!frame) return {false, "cannot locate " + target_of(action)};
    for (const foon::SkillSegment& segment : motion->segments) {
      foon::CartesianDmp dmp(segment.dmp);
      dmp.reset(tcp_m_ - *frame, tcp_q_, segment.dmp.goal_position_m, segment.dmp.goal_orientation,
                segment.dmp.duration_s);
      const foon::CartesianTrajectory path = dmp.rollout(/*dt_s=*/0.01, /*time_factor=*/1.2);
      // A real driver streams `path` (through the target frame to the world)
      // to its Cartesian controller here, then sends segment.gripper_after.
      tcp_m_ = *frame + path.position_m.back();
      tcp_q_ = path.orientation.back();
      if ((path.position_m.back() - segment.dmp.goal_position_m).norm() > 0.01)
        return {false, "the " + segment.label + " motion of " + action.text() + " fell short"};
    }
    return {true, ""};
  }

  foon::ActionContextLibrary& library_;
  foon::Demonstrator& teacher_;
  std::map<std::string, Cell> cells_;
  std::map<std::string, Thing> things_;
  std::string held_;  // empty: the hand is empty
  Eigen::Vector3d tcp_m_{0.3, 0.0, 0.3};
  Eigen::Quaterniond tcp_q_ = Eigen::Quaterniond::Identity();
  std::vector<foon::pddl::PlanStep> executed_;
};

// ---- Planning and executing the recipe ---------------------------------------

struct RecipeRun {
  foon::HierarchicalResult result;
  std::vector<foon::pddl::PlanStep> executed;
  std::size_t demonstrations = 0;
};

/// One Bloody Mary with a fresh TableTopArm, learning into `library`.
RecipeRun make_bloody_mary(foon::ActionContextLibrary& library) {
  const std::string source = FOON_SOURCE_DIR;
  const foon::MicroWorld world = bloody_mary_world();
  const foon::InstanceMap instances(world);
  const foon::FoonGraph recipe = foon::read_foon_file(source + "/data/recipes/bloody_mary.txt");
  const foon::MacroTranslation macro = foon::scene_macro_problem({recipe}, recipe, instances);
  const foon::pddl::Domain micro_domain =
      foon::pddl::parse_domain_file(source + "/pddl/micro_domain.pddl");

  foon::FastDownwardOptions options;  // the Fast Downward of scripts/setup.sh
  options.timeout_s = 60.0;
  options.validate_plans = true;
  foon::FastDownwardPlanner fast_downward(options);
  const foon::HierarchicalPlanner planner(fast_downward, fast_downward,
                                          foon::MicroProblemBuilder(micro_domain, instances));

  StraightLineTeacher teacher;
  TableTopArm robot(world, bloody_mary_placement(), library, teacher);
  RecipeRun run;
  run.result = planner.run(macro, /*perceiver=*/robot, /*executor=*/robot);
  run.executed = robot.executed();
  run.demonstrations = teacher.demonstrations();
  return run;
}

TEST(CustomRobot, MakesBloodyMaryLearningMotionsFromDemonstrations) {
  foon::ActionContextLibrary library;
  const RecipeRun first = make_bloody_mary(library);
  ASSERT_TRUE(first.result.success) << first.result.failure_text();
  EXPECT_EQ(first.result.macro_plan.size(), 9u);  // the recipe's nine units

  // The robot carried out the micro plans, in order, and nothing else.
  std::vector<foon::pddl::PlanStep> planned;
  for (const foon::MacroStepRecord& step : first.result.steps)
    planned.insert(planned.end(), step.micro_plan.begin(), step.micro_plan.end());
  EXPECT_EQ(first.executed, planned);
  EXPECT_EQ(first.result.micro_length(), first.executed.size());

  // One demonstration per context learned; the other actions reused a
  // context (generalized: same skill and classes, same neighbour directions).
  EXPECT_GT(first.demonstrations, 0u);
  EXPECT_EQ(first.demonstrations, library.size());
  EXPECT_LT(library.size(), first.executed.size());

  // A second Bloody Mary with the same library needs fewer demonstrations.
  const std::size_t learned = library.size();
  const RecipeRun second = make_bloody_mary(library);
  ASSERT_TRUE(second.result.success) << second.result.failure_text();
  EXPECT_LT(second.demonstrations, first.demonstrations);
  EXPECT_EQ(library.size(), learned + second.demonstrations);
}

TEST(CustomRobot, RefusesWhatItCannotDoWithAReason) {
  foon::ActionContextLibrary library;
  StraightLineTeacher teacher;
  TableTopArm robot(bloody_mary_world(), bloody_mary_placement(), library, teacher);

  const foon::SkillResult unknown = robot.execute({"dice", {"knife", "celery", "cutting_board"}});
  EXPECT_FALSE(unknown);
  EXPECT_EQ(unknown.reason, "TableTopArm has no skill dice");

  const foon::SkillResult not_held =
      robot.execute({"pour", {"bottle_vodka", "drinking_glass", "vodka"}});
  EXPECT_FALSE(not_held);
  EXPECT_NE(not_held.reason.find("the hand does not hold bottle_vodka"), std::string::npos)
      << not_held.reason;

  ASSERT_TRUE(robot.execute({"pick-from-cell", {"bottle_vodka", "cell_0_1"}}));
  EXPECT_TRUE(robot.perceive().count({"in", {"hand", "bottle_vodka"}}));
  EXPECT_EQ(teacher.demonstrations(), 1u);
  // The arm ended its retreat 0.20 m above the bottle's cell.
  EXPECT_NEAR((robot.tcp_m() - (cell_position_m(0, 1) + Eigen::Vector3d(0, 0, 0.20))).norm(), 0.0,
              0.01);
  const foon::SkillResult occupied = robot.execute({"place-small", {"bottle_vodka", "cell_0_0"}});
  EXPECT_FALSE(occupied);
  EXPECT_NE(occupied.reason.find("cell_0_0 is not a free cell"), std::string::npos)
      << occupied.reason;
  EXPECT_EQ(robot.executed().size(), 1u);  // refused skills change nothing
}

}  // namespace
