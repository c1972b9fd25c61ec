// Graphviz export: shapes, colours, goal nodes, escaping, files.
#include <gtest/gtest.h>

#include <regex>

#include "foon/error.hpp"
#include "foon/graph/foon_reader.hpp"
#include "foon/graph/graphviz_export.hpp"
#include "test_support.hpp"

namespace foon {
namespace {

/// The attribute list of node `id` ("O3", "M0") in the DOT text.
std::string attributes(const std::string& dot, const std::string& id) {
  const std::string prefix = "  " + id + " [";
  const auto start = dot.find(prefix);
  if (start == std::string::npos) return "";
  const auto end = dot.find("];\n", start);
  return dot.substr(start + prefix.size(), end - start - prefix.size());
}

const char* kTwoUnits =
    "O1\tapple\t0\nS1\twhole\nO2\tknife\t1\nS2\tclean\nM1\tslice\tAssumed\tAssumed\n"
    "O1\tapple\t0\t!\nS3\tsliced\nO2\tknife\t1\nS4\tdirty\n//\n"
    "O1\tapple\t0\t!\nS3\tsliced\nO3\tbowl\t0\nS5\tcontains\t{salt}\nM2\tpick-and-place\n"
    "O3\tbowl\t0\nS6\tcontains\t{salt,apple}\n//\n";

TEST(GraphvizExport, ShapesColoursAndEdges) {
  const FoonGraph g = read_foon_string(kTwoUnits);
  const std::string dot = to_dot(g);
  EXPECT_EQ(dot.rfind("digraph foon {\n", 0), 0u);
  EXPECT_EQ(dot.substr(dot.size() - 2), "}\n");
  // Node order: apple whole, knife clean, apple sliced, knife dirty, bowl salt, bowl salt+apple.
  ASSERT_EQ(g.objects().size(), 6u);
  EXPECT_NE(attributes(dot, "O0").find("fillcolor=green"), std::string::npos);  // input only
  EXPECT_NE(attributes(dot, "O1").find("fillcolor=green"), std::string::npos);
  EXPECT_NE(attributes(dot, "O2").find("fillcolor=blue"), std::string::npos);    // both
  EXPECT_NE(attributes(dot, "O3").find("fillcolor=purple"), std::string::npos);  // output only
  EXPECT_NE(attributes(dot, "O4").find("fillcolor=green"), std::string::npos);
  EXPECT_NE(attributes(dot, "O5").find("fillcolor=purple"), std::string::npos);
  for (const char* id : {"O0", "O1", "O2", "O3", "O4", "O5"})
    EXPECT_NE(attributes(dot, id).find("shape=circle"), std::string::npos) << id;
  EXPECT_NE(attributes(dot, "M0").find("shape=box"), std::string::npos);
  EXPECT_NE(attributes(dot, "M0").find("label=\"slice\""), std::string::npos);
  EXPECT_NE(attributes(dot, "M1").find("label=\"pick-and-place\""), std::string::npos);
  for (const char* edge :
       {"O0 -> M0;", "O1 -> M0;", "M0 -> O2;", "M0 -> O3;", "O2 -> M1;", "O4 -> M1;", "M1 -> O5;"})
    EXPECT_NE(dot.find(std::string("  ") + edge + "\n"), std::string::npos) << edge;
  EXPECT_EQ(std::count(dot.begin(), dot.end(), '>'), 7);
  // Labels: type and states.
  EXPECT_NE(attributes(dot, "O5").find("label=\"bowl\\ncontains {salt,apple}\""), std::string::npos)
      << attributes(dot, "O5");
}

TEST(GraphvizExport, GoalNodes) {
  const std::string dot = to_dot(read_foon_string(kTwoUnits));
  EXPECT_NE(attributes(dot, "O2").find("peripheries=2"), std::string::npos);
  EXPECT_NE(attributes(dot, "O2").find("label=\"apple\\nsliced\\n(goal)\""), std::string::npos)
      << attributes(dot, "O2");
  for (const char* id : {"O0", "O1", "O3", "O4", "O5"})
    EXPECT_EQ(attributes(dot, id).find("peripheries"), std::string::npos) << id;
}

TEST(GraphvizExport, EscapesLabels) {
  const FoonGraph g = read_foon_string(
      "O1\t\"quoted\" pan\\lid\t0\nS1\tin\t[a \"b\"]\nM1\tsay \"hi\"\nO1\tpan\t0\n");
  const std::string dot = to_dot(g);
  EXPECT_NE(dot.find("label=\"\\\"quoted\\\" pan\\\\lid\\nin [a \\\"b\\\"]\""), std::string::npos)
      << dot;
  EXPECT_NE(dot.find("label=\"say \\\"hi\\\"\""), std::string::npos) << dot;
  // No unescaped quote inside any label.
  const std::regex label("label=\"((?:[^\"\\\\]|\\\\.)*)\"");
  std::size_t labels = 0;
  for (auto it = std::sregex_iterator(dot.begin(), dot.end(), label); it != std::sregex_iterator();
       ++it)
    ++labels;
  EXPECT_EQ(labels, 3u);
}

TEST(GraphvizExport, WritesFile) {
  const auto dir = test::temp_dir("dot");
  const FoonGraph g = read_foon_string(kTwoUnits);
  write_dot_file(g, dir / "g.dot");
  EXPECT_EQ(test::read_text(dir / "g.dot"), to_dot(g));
  EXPECT_THROW(write_dot_file(g, dir / "missing" / "g.dot"), IoError);
}

TEST(GraphvizExport, EmptyGraph) { EXPECT_EQ(to_dot(FoonGraph()).find("->"), std::string::npos); }

}  // namespace
}  // namespace foon
