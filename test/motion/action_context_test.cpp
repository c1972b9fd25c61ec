#include "foon/motion/action_context.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "foon/error.hpp"

namespace foon {
namespace {

namespace fs = std::filesystem;
using pddl::PlanStep;

constexpr double kPi = 3.14159265358979323846;

// ---- a fake world -------------------------------------------------------------

/// Cells are named cell_R_C; objects stand on a cell given in `cells`.
/// Targets: pick-* -> the object (argument 0), place-* -> the cell
/// (argument 1), anything else -> `target_index` or argument 0.
class FakeGeometry : public ContextGeometry {
 public:
  std::map<std::string, GridCell> cells;
  std::map<std::string, std::string> classes;
  std::map<std::string, std::size_t> target_index;

  std::string target_of(const PlanStep& action) const override {
    std::size_t index = 0;
    if (action.action.rfind("place", 0) == 0) index = 1;
    if (auto it = target_index.find(action.action); it != target_index.end()) index = it->second;
    return index < action.args.size() ? action.args[index] : std::string();
  }
  std::optional<GridCell> cell_of(const std::string& name) const override {
    if (auto it = cells.find(name); it != cells.end()) return it->second;
    int row = 0, col = 0;
    char tail = 0;
    if (std::sscanf(name.c_str(), "cell_%d_%d%c", &row, &col, &tail) == 2)
      return GridCell{row, col};
    return std::nullopt;
  }
  std::string class_of(const std::string& name) const override {
    if (name.rfind("cell_", 0) == 0) return "cell-small";
    if (auto it = classes.find(name); it != classes.end()) return it->second;
    return "unknown";
  }
};

FakeGeometry kitchen() {
  FakeGeometry g;
  g.classes = {{"salt_shaker", "small"},
               {"black_pepper_shaker", "small"},
               {"knife", "long"},
               {"tomato", "ingredient"},
               {"bowl", "wide"}};
  g.cells = {{"salt_shaker", {1, 1}},
             {"black_pepper_shaker", {2, 0}},
             {"knife", {0, 0}},
             {"tomato", {1, 4}},
             {"bowl", {3, 3}}};
  return g;
}

PlanStep step(std::string action, std::vector<std::string> args) {
  return PlanStep{std::move(action), std::move(args)};
}

/// A context recorded in `geometry` (no motion; lookup does not need one).
ActionContext recorded(const std::optional<PlanStep>& previous, const PlanStep& current,
                       const std::optional<PlanStep>& next, const ContextGeometry& geometry,
                       const std::string& label = "approach") {
  ActionContext c;
  c.previous = previous;
  c.current = current;
  c.next = next;
  c.signature = context_signature(previous, current, next, geometry);
  c.target = geometry.target_of(current);
  SkillSegment s;
  s.label = label;
  c.segments.push_back(s);
  return c;
}

fs::path temp_dir(const std::string& name) {
  const char* base = std::getenv("FOON_TEST_TMP");
  fs::path dir = base != nullptr && *base != '\0' ? fs::path(base) : fs::temp_directory_path();
  dir /= "action_context_test-" + std::to_string(::getpid()) + "-" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<std::string> read_lines(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

void write_text(const fs::path& file, const std::string& text) {
  std::ofstream out(file, std::ios::binary);
  out << text;
}

const fs::path kShaker =
    fs::path(FOON_TEST_DATA_DIR) / "motion" / "action_contexts" / "shaker.yaml";

// ---- names ----------------------------------------------------------------

TEST(ActionContextNames, GripperCommandsAndMatchKinds) {
  for (GripperCommand c : {GripperCommand::None, GripperCommand::Open, GripperCommand::Close}) {
    EXPECT_EQ(gripper_command_from_string(to_string(c)), c);
  }
  EXPECT_STREQ(to_string(GripperCommand::Open), "open");
  EXPECT_STREQ(to_string(GripperCommand::Close), "close");
  EXPECT_STREQ(to_string(GripperCommand::None), "none");
  EXPECT_FALSE(gripper_command_from_string("Open"));
  EXPECT_FALSE(gripper_command_from_string(""));
  EXPECT_STREQ(to_string(ContextMatch::Exact), "exact");
  EXPECT_STREQ(to_string(ContextMatch::Generalized), "generalized");
}

// ---- signatures -----------------------------------------------------------

TEST(ActionContextSignature, ClassesAndOffsetsFromTheGeometry) {
  const FakeGeometry g = kitchen();
  const auto s = context_signature(step("pick-from-cell", {"salt_shaker", "cell_1_1"}),
                                   step("place-small", {"salt_shaker", "cell_1_3"}),
                                   step("pick-from-cell", {"bowl", "cell_3_3"}), g);
  EXPECT_EQ(s.current.name, "place-small");
  EXPECT_EQ(s.current.classes, (std::vector<std::string>{"small", "cell-small"}));
  EXPECT_FALSE(s.current.offset);
  ASSERT_TRUE(s.previous);
  EXPECT_EQ(s.previous->name, "pick-from-cell");
  ASSERT_TRUE(s.previous->offset);
  EXPECT_EQ(*s.previous->offset, (GridCell{0, -2}));  // salt at (1,1), target cell (1,3)
  ASSERT_TRUE(s.next);
  EXPECT_EQ(*s.next->offset, (GridCell{2, 0}));  // bowl at (3,3)

  const auto none = context_signature(
      std::nullopt, step("place-small", {"salt_shaker", "cell_1_3"}), std::nullopt, g);
  EXPECT_FALSE(none.previous);
  EXPECT_FALSE(none.next);

  // Unknown cells: no offset.
  const auto unknown =
      context_signature(step("pick-from-cell", {"ghost", "x"}),
                        step("place-small", {"salt_shaker", "cell_1_3"}), std::nullopt, g);
  ASSERT_TRUE(unknown.previous);
  EXPECT_FALSE(unknown.previous->offset);
  EXPECT_EQ(unknown.previous->classes, (std::vector<std::string>{"unknown", "unknown"}));
  const auto unknown_now = context_signature(step("pick-from-cell", {"salt_shaker", "cell_1_1"}),
                                             step("stir", {"ghost"}), std::nullopt, g);
  EXPECT_FALSE(unknown_now.previous->offset);

  ActionSignature a{"pick", {"small"}, GridCell{0, 1}};
  ActionSignature b = a;
  EXPECT_TRUE(a == b);
  b.offset = GridCell{0, 2};
  EXPECT_FALSE(a == b);
  b = a;
  b.offset.reset();
  EXPECT_FALSE(a == b);
  b = a;
  b.classes = {"long"};
  EXPECT_FALSE(a == b);
  b = a;
  b.name = "place";
  EXPECT_FALSE(a == b);
}

// ---- lookup ---------------------------------------------------------------

struct ShakerLibrary {
  FakeGeometry learned = kitchen();
  ActionContextLibrary library;
  PlanStep prev = step("pick-from-cell", {"salt_shaker", "cell_1_1"});
  PlanStep now = step("place-small", {"salt_shaker", "cell_1_3"});
  ShakerLibrary() { library.add(recorded(prev, now, std::nullopt, learned)); }
};

TEST(ActionContextLookup, ExactMatchWinsFirst) {
  ShakerLibrary s;
  // A generalizing context stored before the exact one.
  ActionContextLibrary library;
  library.add(recorded(step("pick-from-cell", {"black_pepper_shaker", "cell_2_0"}),
                       step("place-small", {"black_pepper_shaker", "cell_2_2"}), std::nullopt,
                       s.learned, "first"));
  library.add(recorded(s.prev, s.now, std::nullopt, s.learned, "exact"));
  const auto hit = library.lookup(s.prev, s.now, std::nullopt, s.learned);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->match, ContextMatch::Exact);
  EXPECT_EQ(hit->context, &library.contexts()[1]);

  // Exact needs no geometry at all.
  const FakeGeometry empty;
  const auto blind = s.library.lookup(s.prev, s.now, std::nullopt, empty);
  ASSERT_TRUE(blind);
  EXPECT_EQ(blind->match, ContextMatch::Exact);
  EXPECT_EQ(blind->context, &s.library.contexts()[0]);
}

TEST(ActionContextLookup, GeneralizesToAnotherShakerAndCellsInTheSameDirection) {
  ShakerLibrary s;
  FakeGeometry now = kitchen();
  now.cells["black_pepper_shaker"] = {2, 0};
  // pepper at (2,0), placed at (2,4): offset (0,-4), direction (0,-1) as (0,-2) was.
  const auto hit =
      s.library.lookup(step("pick-from-cell", {"black_pepper_shaker", "cell_2_0"}),
                       step("place-small", {"black_pepper_shaker", "cell_2_4"}), std::nullopt, now);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->match, ContextMatch::Generalized);
  EXPECT_EQ(hit->context, &s.library.contexts()[0]);

  // The same shaker elsewhere, same direction.
  now.cells["salt_shaker"] = {0, 2};
  const auto moved =
      s.library.lookup(step("pick-from-cell", {"salt_shaker", "cell_0_2"}),
                       step("place-small", {"salt_shaker", "cell_0_3"}), std::nullopt, now);
  ASSERT_TRUE(moved);
  EXPECT_EQ(moved->match, ContextMatch::Generalized);
}

TEST(ActionContextLookup, NoMatchWhenDirectionClassOrNameDiffers) {
  ShakerLibrary s;
  FakeGeometry now = kitchen();
  now.cells["black_pepper_shaker"] = {3, 0};
  // Direction (1,-1) instead of (0,-1).
  EXPECT_FALSE(s.library.lookup(step("pick-from-cell", {"black_pepper_shaker", "cell_3_0"}),
                                step("place-small", {"black_pepper_shaker", "cell_2_4"}),
                                std::nullopt, now));
  // Opposite direction (0,+1).
  now.cells["black_pepper_shaker"] = {2, 4};
  EXPECT_FALSE(s.library.lookup(step("pick-from-cell", {"black_pepper_shaker", "cell_2_4"}),
                                step("place-small", {"black_pepper_shaker", "cell_2_1"}),
                                std::nullopt, now));
  // A long object instead of a small one.
  now.cells["knife"] = {2, 0};
  EXPECT_FALSE(s.library.lookup(step("pick-from-cell", {"knife", "cell_2_0"}),
                                step("place-small", {"knife", "cell_2_4"}), std::nullopt, now));
  // Another action name, now and before.
  now.cells["black_pepper_shaker"] = {2, 0};
  EXPECT_FALSE(s.library.lookup(step("pick-from-cell", {"black_pepper_shaker", "cell_2_0"}),
                                step("place-long", {"black_pepper_shaker", "cell_2_4"}),
                                std::nullopt, now));
  EXPECT_FALSE(s.library.lookup(step("pick-from-stack", {"black_pepper_shaker", "cell_2_0"}),
                                step("place-small", {"black_pepper_shaker", "cell_2_4"}),
                                std::nullopt, now));
  // Unknown cell of a_prev's target: no direction, no match against a known one.
  EXPECT_FALSE(s.library.lookup(step("pick-from-cell", {"black_pepper_shaker", "cell_2_0"}),
                                step("place-small", {"black_pepper_shaker", "nowhere"}),
                                std::nullopt, now));
  // Empty library.
  EXPECT_FALSE(ActionContextLibrary().lookup(s.prev, s.now, std::nullopt, now));
}

TEST(ActionContextLookup, AbsentAndPresentNeighboursDoNotMatch) {
  ShakerLibrary s;  // previous present, next absent
  FakeGeometry now = kitchen();
  // previous absent in the query
  EXPECT_FALSE(s.library.lookup(std::nullopt, s.now, std::nullopt, now));
  // next present in the query
  EXPECT_FALSE(s.library.lookup(s.prev, s.now, step("pick-from-cell", {"bowl", "cell_3_3"}), now));
  // stored with both absent: matches only queries with both absent
  ActionContextLibrary bare;
  bare.add(recorded(std::nullopt, s.now, std::nullopt, s.learned));
  EXPECT_FALSE(bare.lookup(s.prev, s.now, std::nullopt, now));
  const auto hit = bare.lookup(
      std::nullopt, step("place-small", {"black_pepper_shaker", "cell_0_0"}), std::nullopt, now);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->match, ContextMatch::Generalized);
  const auto exact = bare.lookup(std::nullopt, s.now, std::nullopt, now);
  ASSERT_TRUE(exact);
  EXPECT_EQ(exact->match, ContextMatch::Exact);
}

TEST(ActionContextLookup, SmallestOffsetDistanceThenEarliestWins) {
  const FakeGeometry g = kitchen();
  FakeGeometry g2 = g, g3 = g, g4 = g;
  g2.cells["salt_shaker"] = {1, 1};   // offset (0,-2) to cell_1_3
  g3.cells["salt_shaker"] = {1, 0};   // offset (0,-3)
  g4.cells["salt_shaker"] = {1, -1};  // offset (0,-4)
  const PlanStep pick = step("pick-from-cell", {"salt_shaker", "cell_1_1"});
  const PlanStep place = step("place-small", {"salt_shaker", "cell_1_3"});
  ActionContextLibrary library;
  library.add(recorded(pick, place, std::nullopt, g2, "two"));
  library.add(recorded(pick, place, std::nullopt, g4, "four"));
  library.add(recorded(pick, place, std::nullopt, g3, "three"));

  FakeGeometry q = g;
  q.cells["black_pepper_shaker"] = {0, 0};
  // Query offset (0,-3): "three" (distance 0) although stored last.
  const auto hit =
      library.lookup(step("pick-from-cell", {"black_pepper_shaker", "cell_0_0"}),
                     step("place-small", {"black_pepper_shaker", "cell_0_3"}), std::nullopt, q);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->match, ContextMatch::Generalized);
  EXPECT_EQ(hit->context->segments.at(0).label, "three");

  // Tie between "two" (0,-2) and "four" (0,-4) for (0,-3): the earliest stored.
  ActionContextLibrary tie;
  tie.add(recorded(pick, place, std::nullopt, g4, "four"));
  tie.add(recorded(pick, place, std::nullopt, g2, "two"));
  const auto tied =
      tie.lookup(step("pick-from-cell", {"black_pepper_shaker", "cell_0_0"}),
                 step("place-small", {"black_pepper_shaker", "cell_0_3"}), std::nullopt, q);
  ASSERT_TRUE(tied);
  EXPECT_EQ(tied->context->segments.at(0).label, "four");

  // Distances add over a_prev and a_next.
  FakeGeometry n1 = g2, n2 = g3;
  n1.cells["bowl"] = {3, 3};  // next offset (2,0): total |0|+|2| vs query
  n2.cells["bowl"] = {2, 3};  // next offset (1,0)
  const PlanStep next = step("pick-from-cell", {"bowl", "cell_3_3"});
  ActionContextLibrary both;
  both.add(recorded(pick, place, next, n1, "a"));  // prev (0,-2), next (2,0)
  both.add(recorded(pick, place, next, n2, "b"));  // prev (0,-3), next (1,0)
  FakeGeometry qn = q;
  // Query a_now at (0,3): prev (0,-3); bowl (3,3): next (3,0). a: 1 + 1, b: 0 + 2: tie -> a.
  qn.cells["bowl"] = {3, 3};
  const auto sum = both.lookup(step("pick-from-cell", {"black_pepper_shaker", "cell_0_0"}),
                               step("place-small", {"black_pepper_shaker", "cell_0_3"}), next, qn);
  ASSERT_TRUE(sum);
  EXPECT_EQ(sum->context->segments.at(0).label, "a");
  qn.cells["bowl"] = {1, 3};  // query next (1,0): a: 1 + 1, b: 0 + 0
  const auto sum2 = both.lookup(step("pick-from-cell", {"black_pepper_shaker", "cell_0_0"}),
                                step("place-small", {"black_pepper_shaker", "cell_0_3"}), next, qn);
  ASSERT_TRUE(sum2);
  EXPECT_EQ(sum2->context->segments.at(0).label, "b");
}

// ---- storage ----------------------------------------------------------------

/// Doubles whose shortest decimal form needs all 17 digits.
struct Noise {
  int k = 0;
  double operator()() {
    ++k;
    return (0.1 + k * 1e-17) * std::pow(-1.37, k % 7) + std::nextafter(1.0 / (k + 3), 2.0);
  }
};

CartesianDmpParameters random_cartesian(Noise& n, int basis) {
  CartesianDmpParameters p;
  p.gains = {n(), n(), n()};
  p.duration_s = n();
  p.centres.resize(basis);
  p.widths.resize(basis);
  p.position_weights.resize(3, basis);
  p.orientation_weights.resize(3, basis);
  for (int i = 0; i < basis; ++i) {
    p.centres[i] = n();
    p.widths[i] = n() * 1e6;
    for (int r = 0; r < 3; ++r) {
      p.position_weights(r, i) = n() * 1e-9;
      p.orientation_weights(r, i) = -n() * 123.0;
    }
  }
  p.start_position_m = {n(), n(), n()};
  p.goal_position_m = {n(), n(), n()};
  p.start_orientation = Eigen::Quaterniond(n(), n(), n(), n());
  p.goal_orientation = Eigen::Quaterniond(-n(), n(), -n(), n());
  return p;
}

ActionContextLibrary random_library() {
  Noise n;
  const FakeGeometry g = kitchen();
  ActionContextLibrary library;
  ActionContext a = recorded(step("pick-from-cell", {"salt_shaker", "cell_1_1"}),
                             step("place-small", {"salt_shaker", "cell_1_3"}),
                             step("pick-from-cell", {"bowl", "cell_3_3"}), g);
  a.segments.clear();
  const GripperCommand commands[] = {GripperCommand::Open, GripperCommand::Close,
                                     GripperCommand::None};
  for (int s = 0; s < 3; ++s) {
    SkillSegment seg;
    seg.label = s == 0 ? "approach" : s == 1 ? "null" : "with \"quotes\": and # hash";
    seg.dmp = random_cartesian(n, 4 + s);
    seg.gripper_after = commands[s];
    seg.hold_s = n();
    a.segments.push_back(seg);
  }
  RhythmicSegment rhythm;
  rhythm.after_segment = 1;
  rhythm.duration_s = n();
  rhythm.dmp.gains = {n(), n(), n()};
  rhythm.dmp.period_s = n();
  rhythm.dmp.width = n();
  rhythm.dmp.centres.resize(5);
  rhythm.dmp.weights.resize(3, 5);
  rhythm.dmp.anchor.resize(3);
  for (int i = 0; i < 5; ++i) {
    rhythm.dmp.centres[i] = n();
    for (int r = 0; r < 3; ++r) rhythm.dmp.weights(r, i) = n() * 1e300;
  }
  for (int r = 0; r < 3; ++r) rhythm.dmp.anchor[r] = n() * 1e-300;
  a.rhythm = rhythm;
  library.add(a);

  // No neighbours, no rhythm, default (empty) DMP parameters, odd values.
  ActionContext b = recorded(std::nullopt, step("stir", {"spoon", "bowl"}), std::nullopt, g, "");
  b.target = "";
  b.segments[0].hold_s = -0.0;
  b.segments[0].dmp.duration_s = 5e-324;  // denormal
  library.add(b);

  // Unknown-cell offsets and negative offsets.
  ActionContext c = recorded(step("pick-from-cell", {"ghost", "cell_9_9"}),
                             step("place-small", {"black_pepper_shaker", "cell_0_0"}),
                             step("pick-from-cell", {"knife", "cell_0_0"}), g);
  c.segments[0].dmp = random_cartesian(n, 1);
  library.add(c);
  return library;
}

void expect_same_matrix(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                        const std::string& what) {
  ASSERT_EQ(a.rows(), b.rows()) << what;
  ASSERT_EQ(a.cols(), b.cols()) << what;
  for (Eigen::Index r = 0; r < a.rows(); ++r) {
    for (Eigen::Index c = 0; c < a.cols(); ++c) {
      EXPECT_EQ(a(r, c), b(r, c)) << what << "(" << r << "," << c << ")";
    }
  }
}

void expect_same_quaternion(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  EXPECT_EQ(a.w(), b.w());
  EXPECT_EQ(a.x(), b.x());
  EXPECT_EQ(a.y(), b.y());
  EXPECT_EQ(a.z(), b.z());
}

void expect_same_gains(const DmpGains& a, const DmpGains& b) {
  EXPECT_EQ(a.alpha_z, b.alpha_z);
  EXPECT_EQ(a.beta_z, b.beta_z);
  EXPECT_EQ(a.alpha_x, b.alpha_x);
}

void expect_same_signature(const std::optional<ActionSignature>& a,
                           const std::optional<ActionSignature>& b) {
  ASSERT_EQ(a.has_value(), b.has_value());
  if (!a) return;
  EXPECT_EQ(a->name, b->name);
  EXPECT_EQ(a->classes, b->classes);
  EXPECT_EQ(a->offset, b->offset);
  EXPECT_TRUE(*a == *b);
}

void expect_same(const ActionContextLibrary& x, const ActionContextLibrary& y) {
  ASSERT_EQ(x.size(), y.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    SCOPED_TRACE("context " + std::to_string(i));
    const ActionContext& a = x.contexts()[i];
    const ActionContext& b = y.contexts()[i];
    EXPECT_EQ(a.previous, b.previous);
    EXPECT_EQ(a.current, b.current);
    EXPECT_EQ(a.next, b.next);
    expect_same_signature(a.signature.previous, b.signature.previous);
    expect_same_signature(a.signature.current, b.signature.current);
    expect_same_signature(a.signature.next, b.signature.next);
    EXPECT_EQ(a.target, b.target);
    ASSERT_EQ(a.segments.size(), b.segments.size());
    for (std::size_t s = 0; s < a.segments.size(); ++s) {
      const SkillSegment& p = a.segments[s];
      const SkillSegment& q = b.segments[s];
      EXPECT_EQ(p.label, q.label);
      EXPECT_EQ(p.gripper_after, q.gripper_after);
      EXPECT_EQ(p.hold_s, q.hold_s);
      EXPECT_EQ(std::signbit(p.hold_s), std::signbit(q.hold_s));
      expect_same_gains(p.dmp.gains, q.dmp.gains);
      EXPECT_EQ(p.dmp.duration_s, q.dmp.duration_s);
      expect_same_matrix(p.dmp.centres, q.dmp.centres, "centres");
      expect_same_matrix(p.dmp.widths, q.dmp.widths, "widths");
      expect_same_matrix(p.dmp.position_weights, q.dmp.position_weights, "position_weights");
      expect_same_matrix(p.dmp.orientation_weights, q.dmp.orientation_weights,
                         "orientation_weights");
      expect_same_matrix(p.dmp.start_position_m, q.dmp.start_position_m, "start_position_m");
      expect_same_matrix(p.dmp.goal_position_m, q.dmp.goal_position_m, "goal_position_m");
      expect_same_quaternion(p.dmp.start_orientation, q.dmp.start_orientation);
      expect_same_quaternion(p.dmp.goal_orientation, q.dmp.goal_orientation);
    }
    ASSERT_EQ(a.rhythm.has_value(), b.rhythm.has_value());
    if (a.rhythm) {
      EXPECT_EQ(a.rhythm->after_segment, b.rhythm->after_segment);
      EXPECT_EQ(a.rhythm->duration_s, b.rhythm->duration_s);
      expect_same_gains(a.rhythm->dmp.gains, b.rhythm->dmp.gains);
      EXPECT_EQ(a.rhythm->dmp.period_s, b.rhythm->dmp.period_s);
      EXPECT_EQ(a.rhythm->dmp.width, b.rhythm->dmp.width);
      expect_same_matrix(a.rhythm->dmp.centres, b.rhythm->dmp.centres, "rhythm centres");
      expect_same_matrix(a.rhythm->dmp.weights, b.rhythm->dmp.weights, "rhythm weights");
      expect_same_matrix(a.rhythm->dmp.anchor, b.rhythm->dmp.anchor, "rhythm anchor");
    }
  }
}

TEST(ActionContextStorage, SaveLoadRoundTripIsExact) {
  const fs::path dir = temp_dir("roundtrip");
  const fs::path file = dir / "nested" / "deeper" / "library.yaml";  // parents created
  const ActionContextLibrary library = random_library();
  library.save(file);
  ASSERT_TRUE(fs::exists(file));
  const ActionContextLibrary loaded = ActionContextLibrary::load(file);
  expect_same(library, loaded);

  // Saved again: the same text; only the file itself in its folder (no temporaries).
  const fs::path again = dir / "nested" / "deeper" / "again.yaml";
  loaded.save(again);
  std::ifstream a(file), b(again);
  std::stringstream ta, tb;
  ta << a.rdbuf();
  tb << b.rdbuf();
  EXPECT_EQ(ta.str(), tb.str());
  EXPECT_NE(ta.str().find("format: foon-action-contexts"), std::string::npos);
  // Overwriting an existing file works.
  library.save(again);
  std::size_t entries = 0;
  for (const auto& entry : fs::directory_iterator(dir / "nested" / "deeper")) {
    ++entries;
    EXPECT_EQ(entry.path().string().find(".tmp-"), std::string::npos) << entry.path();
  }
  EXPECT_EQ(entries, 2u);

  // An empty library too.
  ActionContextLibrary().save(dir / "empty.yaml");
  EXPECT_TRUE(ActionContextLibrary::load(dir / "empty.yaml").empty());
  fs::remove_all(dir);
}

TEST(ActionContextStorage, LoadsTheHandWrittenFile) {
  const ActionContextLibrary library = ActionContextLibrary::load(kShaker);
  ASSERT_EQ(library.size(), 1u);
  const ActionContext& c = library.contexts()[0];
  EXPECT_EQ(c.previous, step("pick-from-cell", {"salt_shaker", "cell_1_1"}));
  EXPECT_EQ(c.current, step("place-small", {"salt_shaker", "cell_1_3"}));
  EXPECT_FALSE(c.next);
  ASSERT_TRUE(c.signature.previous);
  EXPECT_EQ(c.signature.previous->offset, (GridCell{0, -2}));
  EXPECT_EQ(c.target, "cell_1_3");
  ASSERT_EQ(c.segments.size(), 1u);
  EXPECT_EQ(c.segments[0].gripper_after, GripperCommand::Open);
  EXPECT_EQ(c.segments[0].hold_s, 0.5);
  EXPECT_EQ(c.segments[0].dmp.basis_count(), 2u);
  EXPECT_EQ(c.segments[0].dmp.position_weights(1, 0), 0.3);
  EXPECT_EQ(c.segments[0].dmp.start_orientation.x(), 1.0);
  EXPECT_EQ(c.segments[0].dmp.start_orientation.w(), 0.0);
  ASSERT_TRUE(c.rhythm);
  EXPECT_EQ(c.rhythm->dmp.weights(2, 1), 6.0);
  EXPECT_EQ(c.rhythm->dmp.anchor[2], 0.1);

  // It generalizes to the pepper shaker as stored.
  FakeGeometry now = kitchen();
  const auto hit =
      library.lookup(step("pick-from-cell", {"black_pepper_shaker", "cell_2_0"}),
                     step("place-small", {"black_pepper_shaker", "cell_2_4"}), std::nullopt, now);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->match, ContextMatch::Generalized);
}

struct Malformed {
  const char* name;
  std::size_t line;         ///< 1-based line of shaker.yaml to replace (0: whole text below)
  const char* replacement;  ///< the new line (or the whole text)
  std::size_t error_line;   ///< expected ParseError line
  const char* expected;     ///< expected part of the message
};

TEST(ActionContextStorage, MalformedFilesNameFileLineAndWhatWasExpected) {
  const std::vector<std::string> lines = read_lines(kShaker);
  ASSERT_EQ(lines.size(), 39u);
  const Malformed cases[] = {
      {"not_yaml", 15, "        hold_s: 0.5: 3", 15, "not valid YAML"},
      {"format", 1, "format: foon-recipes", 1, "expected 'foon-action-contexts'"},
      {"version", 2, "version: 2", 2, "unsupported version 2"},
      {"version_type", 2, "version: one", 2, "expected an integer"},
      {"missing_key", 15, "        # no hold_s", 13, "missing key 'hold_s'"},
      {"missing_top", 1, "# no format", 2, "missing key 'format'"},
      {"wrong_type_number", 15, "        hold_s: fast", 15, "expected a number, got 'fast'"},
      {"wrong_type_list", 18, "          duration_s: [1]", 18, "duration_s: expected a number"},
      {"wrong_type_map", 11, "    target: {a: 1}", 11, "expected a string, got a map"},
      {"wrong_type_string", 11, "    target: [a]", 11, "target: expected a string"},
      {"unknown_key", 15, "        hold_time: 0.5", 15, "unknown key 'hold_time'"},
      {"unknown_top", 2, "version: 1\nauthor: me", 3, "unknown key 'author'"},
      {"duplicate_key", 15, "        label: again", 15, "duplicate key 'label'"},
      {"ragged_matrix", 23, "            - [0.3]", 23, "expected a row of 2 numbers"},
      {"weights_vs_centres", 38, "        weights: [[1, 2, 3], [3, 4, 5], [5, 6, 7]]", 38,
       "expected 3 rows of 2 weights"},
      {"position_weights_rows", 24, "", 22, "expected 3 rows of 2 weights"},
      {"widths_vs_centres", 20, "          widths: [2]", 20, "expected 2 widths"},
      {"quaternion", 28, "          start_orientation: [0, 1, 0]", 28, "[w, x, y, z]"},
      {"vector3", 26, "          start_position_m: [0, 0]", 26, "[x, y, z]"},
      {"offset", 8,
       "      previous: {name: pick-from-cell, classes: [small, cell-small], offset: [0]}", 8,
       "[d_row, d_col]"},
      {"gripper", 14, "        gripper_after: squeeze", 14, "unknown gripper command 'squeeze'"},
      {"plan_step", 5, "    current: \"place-small salt_shaker cell_1_3\"", 5,
       "expected a plan step"},
      {"plan_step_two", 5, "    current: \"(a x) (b y)\"", 5, "expected a plan step"},
      {"plan_step_empty", 4, "  - previous: \"()\"", 4, "expected a plan step"},
      {"plan_step_comment", 4, "  - previous: \"; (a)\"", 4, "expected a plan step"},
      {"after_segment", 31, "      after_segment: 1", 31, "expected the index of one of the 1"},
      {"after_segment_negative", 31, "      after_segment: -1", 31, "non-negative"},
      {"gains", 17, "          gains: {alpha_z: 25, beta_z: 6.25}", 17, "missing key 'alpha_x'"},
  };
  const fs::path dir = temp_dir("malformed");
  for (const Malformed& c : cases) {
    SCOPED_TRACE(c.name);
    std::vector<std::string> edited = lines;
    edited[c.line - 1] = c.replacement;
    std::string text;
    for (const std::string& l : edited) text += l + "\n";
    const fs::path file = dir / (std::string(c.name) + ".yaml");
    write_text(file, text);
    try {
      (void)ActionContextLibrary::load(file);
      ADD_FAILURE() << "no error";
    } catch (const ParseError& e) {
      const std::string what = e.what();
      EXPECT_EQ(e.file(), file.string());
      EXPECT_EQ(what.rfind(file.string() + ":", 0), 0u) << what;
      if (c.error_line > 0) {
        EXPECT_EQ(e.line(), c.error_line) << what;
        EXPECT_NE(what.find(file.string() + ":" + std::to_string(c.error_line) + ":"),
                  std::string::npos)
            << what;
      } else {
        EXPECT_GE(e.line(), 1u) << what;
      }
      EXPECT_NE(what.find(c.expected), std::string::npos) << what;
    }
  }

  // Whole-file problems.
  struct Whole {
    const char* text;
    std::size_t line;
    const char* expected;
  };
  const Whole whole[] = {
      {"", 1, "expected a map"},
      {"- a\n- b\n", 1, "expected a map"},
      {"just text\n", 1, "expected a map"},
      {"{a: [}\n", 1, "not valid YAML"},
      {"format: foon-action-contexts\nversion: 1\ncontexts: 7\n", 3,
       "expected a list of action contexts"},
      {"format: foon-action-contexts\nversion: 1\ncontexts:\n  - 7\n", 4,
       "contexts[0]: expected a map"},
  };
  int k = 0;
  for (const auto& [text, line, expected] : whole) {
    const fs::path file = dir / ("whole_" + std::to_string(k++) + ".yaml");
    write_text(file, text);
    try {
      (void)ActionContextLibrary::load(file);
      ADD_FAILURE() << "no error for '" << text << "'";
    } catch (const ParseError& e) {
      const std::string what = e.what();
      EXPECT_EQ(e.line(), line) << what;
      EXPECT_EQ(what.rfind(file.string() + ":" + std::to_string(line) + ":", 0), 0u) << what;
      EXPECT_NE(what.find(expected), std::string::npos) << what;
    }
  }
  fs::remove_all(dir);
}

TEST(ActionContextStorage, UnreadableFilesAreIoErrors) {
  const fs::path dir = temp_dir("unreadable");
  EXPECT_THROW((void)ActionContextLibrary::load(dir / "missing.yaml"), IoError);
  EXPECT_THROW((void)ActionContextLibrary::load(dir), IoError);
  try {
    (void)ActionContextLibrary::load(dir / "missing.yaml");
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.yaml"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

TEST(ActionContextStorage, UnwritableDestinationsAreIoErrorsAndLeaveNothing) {
  const fs::path dir = temp_dir("unwritable");
  const ActionContextLibrary library = random_library();
  // The parent "folder" is a regular file.
  write_text(dir / "plain", "x");
  EXPECT_THROW(library.save(dir / "plain" / "library.yaml"), IoError);
  // The destination is a folder (the rename fails after the temporary was written).
  fs::create_directories(dir / "folder" / "library.yaml");
  EXPECT_THROW(library.save(dir / "folder" / "library.yaml"), IoError);
  std::size_t entries = 0;
  for (const auto& entry : fs::directory_iterator(dir / "folder")) {
    ++entries;
    EXPECT_TRUE(fs::is_directory(entry.path())) << entry.path();
  }
  EXPECT_EQ(entries, 1u);
  // A read-only folder (not for root, who may write anyway).
  if (::geteuid() != 0) {
    const fs::path locked = dir / "locked";
    fs::create_directories(locked);
    fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
    EXPECT_THROW(library.save(locked / "library.yaml"), IoError);
    EXPECT_TRUE(fs::is_empty(locked));
    fs::permissions(locked, fs::perms::owner_all);
  }
  fs::remove_all(dir);
}

// ---- learning ---------------------------------------------------------------

CartesianTrajectory minimum_jerk(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                 const Eigen::Quaterniond& q_from, const Eigen::Quaterniond& q_to,
                                 double duration_s, int samples) {
  CartesianTrajectory t;
  for (int i = 0; i < samples; ++i) {
    const double time = duration_s * i / (samples - 1);
    const double s = time / duration_s;
    const double blend = 10 * std::pow(s, 3) - 15 * std::pow(s, 4) + 6 * std::pow(s, 5);
    t.push_back(time, from + blend * (to - from), q_from.slerp(blend, q_to));
  }
  return t;
}

TEST(ActionContextLearning, TwoSegmentsAndARhythmReproduceTheDemonstration) {
  const FakeGeometry g = kitchen();
  const Eigen::Quaterniond down(0.0, 1.0, 0.0, 0.0);
  const Eigen::Quaterniond tilted =
      (Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY()) * down).normalized();
  Demonstration demo;
  demo.target = "bowl";
  DemonstratedSegment approach;
  approach.label = "approach";
  approach.trajectory = minimum_jerk({0.0, -0.1, 0.3}, {0.02, 0.0, 0.12}, down, tilted, 1.2, 241);
  approach.gripper_after = GripperCommand::Close;
  approach.hold_s = 0.25;
  DemonstratedSegment lift;
  lift.label = "lift";
  lift.trajectory = minimum_jerk({0.02, 0.0, 0.12}, {0.0, 0.0, 0.2}, tilted, down, 0.8, 161);
  lift.gripper_after = GripperCommand::Open;
  lift.hold_s = 0.5;
  demo.segments = {approach, lift};
  RhythmicDemonstration rhythm;
  const int m = 60;
  rhythm.samples.resize(m, 3);
  for (int i = 0; i < m; ++i) {
    const double phi = 2 * kPi * i / m;
    rhythm.samples.row(i) << 0.03 * std::cos(phi), 0.03 * std::sin(phi), 0.1;
  }
  rhythm.period_s = 1.0;
  rhythm.duration_s = 3.0;
  rhythm.after_segment = 0;
  demo.rhythm = rhythm;

  const PlanStep prev = step("pick-from-cell", {"knife", "cell_0_0"});
  const PlanStep now = step("stir", {"knife", "bowl"});
  FakeGeometry stir = g;
  stir.target_index["stir"] = 1;
  const ActionContext c = learn_action_context(prev, now, std::nullopt, demo, stir, 20);

  EXPECT_EQ(c.previous, prev);
  EXPECT_EQ(c.current, now);
  EXPECT_FALSE(c.next);
  EXPECT_EQ(c.target, "bowl");
  const ContextSignature expected = context_signature(prev, now, std::nullopt, stir);
  ASSERT_TRUE(c.signature.previous);
  EXPECT_TRUE(*c.signature.previous == *expected.previous);
  EXPECT_EQ(c.signature.previous->offset, (GridCell{-3, -3}));  // knife (0,0), bowl (3,3)
  EXPECT_TRUE(c.signature.current == expected.current);
  ASSERT_EQ(c.segments.size(), 2u);
  for (std::size_t s = 0; s < 2; ++s) {
    SCOPED_TRACE(s);
    const DemonstratedSegment& d = demo.segments[s];
    const SkillSegment& seg = c.segments[s];
    EXPECT_EQ(seg.label, d.label);
    EXPECT_EQ(seg.gripper_after, d.gripper_after);
    EXPECT_EQ(seg.hold_s, d.hold_s);
    EXPECT_EQ(seg.dmp.basis_count(), 20u);
    EXPECT_NEAR(seg.dmp.duration_s, d.trajectory.duration_s(), 1e-12);
    EXPECT_LT((seg.dmp.start_position_m - d.trajectory.position_m.front()).norm(), 1e-9);
    EXPECT_LT((seg.dmp.goal_position_m - d.trajectory.position_m.back()).norm(), 1e-9);

    CartesianDmp dmp(seg.dmp);
    dmp.reset();
    const CartesianTrajectory out = dmp.rollout(0.001);
    ASSERT_FALSE(out.empty());
    EXPECT_LT((out.position_m.front() - d.trajectory.position_m.front()).norm(), 1e-6);
    EXPECT_LT((out.position_m.back() - d.trajectory.position_m.back()).norm(), 5e-3);
    EXPECT_LT(out.orientation.back().angularDistance(d.trajectory.orientation.back()), 0.03);
    // Half way through, close to the demonstration too.
    const std::size_t half_demo = d.trajectory.size() / 2;
    const std::size_t half_out =
        static_cast<std::size_t>(std::lround(d.trajectory.time_s[half_demo] / 0.001));
    ASSERT_LT(half_out, out.size());
    EXPECT_LT((out.position_m[half_out] - d.trajectory.position_m[half_demo]).norm(), 1e-2);
  }
  ASSERT_TRUE(c.rhythm);
  EXPECT_EQ(c.rhythm->after_segment, 0u);
  EXPECT_EQ(c.rhythm->duration_s, 3.0);
  EXPECT_EQ(c.rhythm->dmp.period_s, 1.0);
  EXPECT_EQ(c.rhythm->dmp.weights.rows(), 3);
  EXPECT_EQ(c.rhythm->dmp.centres.size(), c.rhythm->dmp.weights.cols());
  ASSERT_EQ(c.rhythm->dmp.anchor.size(), 3);
  EXPECT_NEAR(c.rhythm->dmp.anchor[2], 0.1, 1e-6);

  // Stored and found again.
  ActionContextLibrary library;
  library.add(c);
  const fs::path dir = temp_dir("learned");
  library.save(dir / "learned.yaml");
  const ActionContextLibrary loaded = ActionContextLibrary::load(dir / "learned.yaml");
  expect_same(library, loaded);
  const auto hit = loaded.lookup(prev, now, std::nullopt, stir);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->match, ContextMatch::Exact);
  fs::remove_all(dir);

  // Bad rhythm shapes are input errors.
  Demonstration bad = demo;
  bad.rhythm->samples.resize(10, 2);
  EXPECT_THROW(learn_action_context(prev, now, std::nullopt, bad, stir), InputError);
  bad = demo;
  bad.rhythm->after_segment = 2;
  EXPECT_THROW(learn_action_context(prev, now, std::nullopt, bad, stir), InputError);
  bad = demo;
  bad.segments.clear();
  bad.rhythm.reset();
  EXPECT_THROW(learn_action_context(prev, now, std::nullopt, bad, stir), InputError);
}

}  // namespace
}  // namespace foon
