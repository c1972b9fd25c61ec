// Writer: exact output, round trips, unrepresentable values, atomic files.
#include <gtest/gtest.h>

#include "foon/error.hpp"
#include "foon/graph/foon_reader.hpp"
#include "foon/graph/foon_writer.hpp"
#include "test_support.hpp"

namespace foon {
namespace {

using test::data_path;
namespace fs = std::filesystem;

TEST(FoonWriter, ExactText) {
  const FoonGraph g = read_foon_string(
      "//\r\n"
      "O277\tmixer\t0 \r\nS79\toff (ready)\r\n"
      "O73\tcarton\t1\r\nS23\tcontains\t{heavy cream, refined sugar,}\r\n"
      "M54\tpour\t<1:06-1:10>\r\n"
      "O270\tmeasuring cup\t0\t8\r\nS23\tcontains\t[parchment paper]\r\nS81\ton\t[]\r\n"
      "O483\twhipped cream\t1\t!\r\n"
      "# Source:\thttps://www.youtube.com/watch?v=jWvoUR_s1Vs \r\n"
      "//\r\n"
      "O483\twhipped cream\t1\r\nM1\tserve\r\nO483\twhipped cream\t0\t2\r\nS5\tserved\r\n");
  const std::string expected =
      "# Source:\thttps://www.youtube.com/watch?v=jWvoUR_s1Vs\n"
      "O277\tmixer\t0\n"
      "S79\toff (ready)\n"
      "O73\tcarton\t1\n"
      "S23\tcontains\t{heavy cream,refined sugar}\n"
      "M54\tpour\t<1:06-1:10>\n"
      "O270\tmeasuring cup\t0\t8\n"
      "S23\tcontains\t[parchment paper]\n"
      "S81\ton\t[]\n"
      "O483\twhipped cream\t1\t!\n"
      "//\n"
      "O483\twhipped cream\t1\t!\n"
      "M1\tserve\n"
      "O483\twhipped cream\t0\t2\n"
      "S5\tserved\n"
      "//\n";
  EXPECT_EQ(write_foon_string(g), expected);
  EXPECT_EQ(write_foon_unit(g, g.units()[1]),
            "O483\twhipped cream\t1\t!\nM1\tserve\nO483\twhipped cream\t0\t2\nS5\tserved\n//\n");
  EXPECT_EQ(write_foon_string(FoonGraph()), "");
}

TEST(FoonWriter, GoalAndAnnotationTogether) {
  const FoonGraph g = read_foon_string("O1\ta\t0\t!\t7\nM1\tm\tAssumed\tAssumed\nO2\tb\t1\n");
  EXPECT_EQ(write_foon_string(g), "O1\ta\t0\t7\t!\nM1\tm\tAssumed\tAssumed\nO2\tb\t1\n//\n");
}

TEST(FoonWriter, RoundTripOfTestFiles) {
  for (const char* name : {"format_variants.txt", "cocktail.txt", "cocktail_variant.txt"}) {
    SCOPED_TRACE(name);
    const FoonGraph g = read_foon_file(data_path(name));
    const std::string text = write_foon_string(g);
    const FoonGraph back = read_foon_string(text);
    EXPECT_EQ(back, g);
    EXPECT_EQ(write_foon_string(back), text);
  }
}

TEST(FoonWriter, RoundTripKeepsWrittenOrderOfStatesAndIngredients) {
  const FoonGraph g = read_foon_string(
      "O1\tbowl\t0\nS9\tcovered\nS2\tcontains\t{sugar,flour,egg}\nM1\tshake\n"
      "O1\tbowl\t0\nS2\tcontains\t{egg,sugar,flour}\nS9\tcovered\nS3\tshaken\n//\n"
      // The same node as the first input, states in another order: shared, first order kept.
      "O1\tbowl\t1\nS2\tcontains\t{flour,egg,sugar}"
      "\nS9\tcovered\nM2\twait\nO1\tbowl\t0\nS4\tsettled\n//\n");
  ASSERT_EQ(g.units()[1].inputs[0].node, g.units()[0].inputs[0].node);
  const std::string text = write_foon_string(g);
  EXPECT_NE(text.find("S9\tcovered\nS2\tcontains\t{sugar,flour,egg}\nM1"), std::string::npos)
      << text;
  EXPECT_NE(text.find("S2\tcontains\t{egg,sugar,flour}\nS9\tcovered\nS3"), std::string::npos)
      << text;
  EXPECT_EQ(read_foon_string(text), g);
}

TEST(FoonWriter, ProgrammaticGraphRoundTrips) {
  FoonGraph g;
  g.add_source("https://example.org/video");
  ObjectNode bowl = test::make_node("bowl", {"empty"}, "46");
  ObjectNode full = test::make_node("bowl", {}, "46");
  ObjectState contains;
  contains.id = "23";
  contains.name = "contains";
  contains.ingredients = std::vector<std::string>{"salt"};
  full.states.push_back(contains);
  full.is_goal = true;
  FunctionalUnit unit;
  unit.inputs = {UnitObject{g.add_object(bowl), false, ""}};
  unit.motion.type_id = "54";
  unit.motion.type = "pour";
  unit.motion.time = {"1:00", "1:05"};
  unit.outputs = {UnitObject{g.add_object(full), true, "3"}};
  g.add_unit(unit);
  EXPECT_EQ(read_foon_string(write_foon_string(g)), g);
}

FoonGraph simple_graph() {
  return read_foon_string(
      "O1\tbowl\t0\nS1\tempty\nM1\tpour\tAssumed\nO1\tbowl\t1\nS2\tcontains\t{salt}\n");
}

/// A copy of simple_graph() with one value changed by `change`.
template <typename Change>
FoonGraph changed(Change change) {
  const FoonGraph g = simple_graph();
  FoonGraph out;
  std::vector<ObjectNode> nodes = g.objects();
  FunctionalUnit unit = g.units()[0];
  change(nodes, unit);
  for (const auto& n : nodes) out.add_object(n);
  out.add_unit(unit);
  return out;
}

TEST(FoonWriter, RefusalsShowTheValueWithoutRawControlCharacters) {
  using Nodes = std::vector<ObjectNode>;
  try {
    write_foon_string(changed([](Nodes& n, FunctionalUnit&) { n[0].type = "a\tb\rc"; }));
    FAIL() << "written";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "cannot write FOON: object type 'a\\tb\\rc' contains a tab or line break");
  }
}

TEST(FoonWriter, RefusesValuesTheFormatCannotHold) {
  using Nodes = std::vector<ObjectNode>;
  EXPECT_NO_THROW(write_foon_string(changed([](Nodes&, FunctionalUnit&) {})));
  EXPECT_THROW(write_foon_string(changed([](Nodes& n, FunctionalUnit&) { n[0].type = "a\tb"; })),
               InputError);
  EXPECT_THROW(write_foon_string(changed([](Nodes& n, FunctionalUnit&) { n[0].type = "a\nb"; })),
               InputError);
  EXPECT_THROW(write_foon_string(changed([](Nodes& n, FunctionalUnit&) { n[0].type = " bowl"; })),
               InputError);
  EXPECT_THROW(write_foon_string(changed([](Nodes& n, FunctionalUnit&) { n[0].type = ""; })),
               InputError);
  EXPECT_THROW(write_foon_string(changed([](Nodes& n, FunctionalUnit&) { n[0].type_id = "x1"; })),
               InputError);
  EXPECT_THROW(
      write_foon_string(changed([](Nodes& n, FunctionalUnit&) { n[0].states[0].id = ""; })),
      InputError);
  EXPECT_THROW(
      write_foon_string(changed([](Nodes& n, FunctionalUnit&) { n[0].states[0].name = ""; })),
      InputError);
  EXPECT_THROW(write_foon_string(changed(
                   [](Nodes& n, FunctionalUnit&) { n[0].states[0].relative_object = "a]b"; })),
               InputError);
  EXPECT_THROW(write_foon_string(changed([](Nodes& n, FunctionalUnit&) {
                 n[1].states[0].ingredients = std::vector<std::string>{"salt,pepper"};
               })),
               InputError);
  EXPECT_THROW(write_foon_string(changed([](Nodes& n, FunctionalUnit&) {
                 n[1].states[0].ingredients = std::vector<std::string>{""};
               })),
               InputError);
  EXPECT_THROW(write_foon_string(changed([](Nodes& n, FunctionalUnit&) {
                 n[1].states[0].relative_object = "box";  // and ingredients
               })),
               InputError);
  EXPECT_THROW(
      write_foon_string(changed([](Nodes&, FunctionalUnit& u) { u.inputs[0].annotation = "!"; })),
      InputError);
  EXPECT_THROW(write_foon_string(changed([](Nodes&, FunctionalUnit& u) { u.motion.type_id = ""; })),
               InputError);
  EXPECT_THROW(
      write_foon_string(changed([](Nodes&, FunctionalUnit& u) { u.motion.type = "po ur "; })),
      InputError);
  EXPECT_THROW(write_foon_string(changed([](Nodes&, FunctionalUnit& u) { u.motion.time = {""}; })),
               InputError);
  EXPECT_THROW(write_foon_string(changed([](Nodes&, FunctionalUnit& u) { u.outputs.clear(); })),
               InputError);
  EXPECT_THROW(write_foon_string(changed([](Nodes&, FunctionalUnit& u) { u.inputs.clear(); })),
               InputError);
}

// ---- files ------------------------------------------------------------------

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

TEST(FoonWriterFile, WritesAndReplacesAtomically) {
  const fs::path dir = test::temp_dir("writer_atomic");
  const fs::path path = dir / "out.foon";
  const FoonGraph g = read_foon_file(data_path("cocktail.txt"));
  write_foon_file(g, path);
  EXPECT_EQ(test::read_text(path), write_foon_string(g));
  EXPECT_EQ(read_foon_file(path), g);
  // Replacing an existing file.
  write_foon_file(simple_graph(), path);
  EXPECT_EQ(read_foon_file(path), simple_graph());
  EXPECT_EQ(entries(dir), std::vector<std::string>{"out.foon"});  // no temporary left
}

TEST(FoonWriterFile, FailuresThrowIoErrorAndLeaveNothing) {
  const fs::path dir = test::temp_dir("writer_fail");
  EXPECT_THROW(write_foon_file(simple_graph(), dir / "missing" / "out.foon"), IoError);
  fs::create_directories(dir / "taken");
  EXPECT_THROW(write_foon_file(simple_graph(), dir / "taken"), IoError);
  EXPECT_EQ(entries(dir), std::vector<std::string>{"taken"});
  EXPECT_TRUE(fs::is_empty(dir / "taken"));
  // A graph that cannot be written leaves the old file untouched.
  const fs::path path = dir / "keep.foon";
  test::write_text(path, "old");
  EXPECT_THROW(
      write_foon_file(changed([](std::vector<ObjectNode>& n, FunctionalUnit&) { n[0].type = ""; }),
                      path),
      InputError);
  EXPECT_EQ(test::read_text(path), "old");
  EXPECT_THROW(write_file_atomically(dir / "", "x"), IoError);
}

// ---- the public dataset (FOON_DATASET_DIR) -----------------------------------------

TEST(FoonDataset, EveryFileRoundTripsExactly) {
  const auto dir = test::dataset_dir();
  if (!dir) GTEST_SKIP() << "FOON_DATASET_DIR not set";
  ASSERT_TRUE(fs::is_directory(*dir)) << "FOON_DATASET_DIR=" << dir->string();
  const auto files = test::dataset_files(*dir);
  ASSERT_FALSE(files.empty());
  for (const auto& file : files) {
    SCOPED_TRACE(file.string());
    const FoonGraph g = test::read_dataset_file(file);
    const std::string text = write_foon_string(g);
    const FoonGraph back = read_foon_string(text, file.filename().string());
    EXPECT_EQ(back, g);
    EXPECT_EQ(write_foon_string(back), text);
    EXPECT_EQ(back.objects().size(), g.objects().size());
    EXPECT_EQ(back.sources(), g.sources());
  }
}

}  // namespace
}  // namespace foon
