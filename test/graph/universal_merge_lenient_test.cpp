// Universal FOON over files read leniently: one irregular file or one unit the
// format cannot write does not stop the merge; the rest is merged. With the
// public dataset (FOON_DATASET_DIR), all files plus a copy of one with a `00`
// motion identifier merge to the dataset's universal FOON.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "foon/error.hpp"
#include "foon/graph/foon_reader.hpp"
#include "foon/graph/foon_writer.hpp"
#include "foon/graph/universal_merge.hpp"
#include "test_support.hpp"

namespace foon {
namespace {

using test::data_path;

FoonGraph read_lenient(const std::filesystem::path& path, ReadReport* report = nullptr) {
  ReadReport local;
  return read_foon_file(path, lenient_read_options(), report ? *report : local);
}

TEST(UniversalMergeLenient, FileWithIrregularLinesMergesWithTheOthers) {
  const FoonGraph cocktail = read_foon_file(data_path("cocktail.txt"));
  ReadReport report;
  const FoonGraph irregular = read_lenient(data_path("hand_written_irregular.txt"), &report);
  ASSERT_EQ(irregular.units().size(), 2u);  // the unit with motion identifier 'yes' is left out
  EXPECT_EQ(report.normalized.size(), 1u);
  EXPECT_EQ(report.units_left_out.size(), 1u);

  const FoonGraph merged = merge_universal({cocktail, irregular});
  EXPECT_EQ(merged.units().size(), cocktail.units().size() + irregular.units().size());
  EXPECT_EQ(merged, merge_universal({irregular, cocktail}));
  // The `00` object reads as `0`: the merged text is regular FOON.
  EXPECT_EQ(read_foon_string(write_foon_string(merged)), merged);
}

/// A graph with one unit whose type holds a line break (the writer refuses it)
/// and one regular unit.
FoonGraph graph_with_an_unwritable_unit() {
  FoonGraph g;
  const NodeIndex bad = g.add_object(test::make_node("bo\nwl", {"empty"}));
  const NodeIndex bad_out = g.add_object(test::make_node("bo\nwl", {"full"}));
  const NodeIndex cup = g.add_object(test::make_node("cup", {"empty"}, "2"));
  const NodeIndex cup_out = g.add_object(test::make_node("cup", {"full"}, "2"));
  FunctionalUnit fill_bowl;
  fill_bowl.motion.type_id = "1";
  fill_bowl.motion.type = "fill";
  fill_bowl.inputs.push_back(UnitObject{bad, false, ""});
  fill_bowl.outputs.push_back(UnitObject{bad_out, false, ""});
  g.add_unit(fill_bowl);
  FunctionalUnit fill_cup = fill_bowl;
  fill_cup.inputs = {UnitObject{cup, false, ""}};
  fill_cup.outputs = {UnitObject{cup_out, false, ""}};
  g.add_unit(fill_cup);
  return g;
}

TEST(UniversalMergeLenient, UnitThatCannotBeWrittenIsLeftOutWhenCollected) {
  const FoonGraph bad = graph_with_an_unwritable_unit();
  const FoonGraph cocktail = read_foon_file(data_path("cocktail.txt"));
  EXPECT_THROW(merge_universal({cocktail, bad}), InputError);

  std::vector<MergeUnitLeftOut> left_out;
  const FoonGraph merged = merge_universal({cocktail, bad}, &left_out);
  ASSERT_EQ(left_out.size(), 1u);
  EXPECT_EQ(left_out[0].graph, 1u);
  EXPECT_EQ(left_out[0].unit, 0u);
  EXPECT_NE(left_out[0].reason.find("bo\\nwl"), std::string::npos) << left_out[0].reason;
  EXPECT_EQ(merged.units().size(), cocktail.units().size() + 1);
  for (const auto& node : merged.objects()) EXPECT_NE(node.type, "bo\nwl");

  // The same units are left out in any order of the graphs, and the result is the same.
  std::vector<MergeUnitLeftOut> reversed;
  EXPECT_EQ(merge_universal({bad, cocktail}, &reversed), merged);
  ASSERT_EQ(reversed.size(), 1u);
  EXPECT_EQ(reversed[0].graph, 0u);
}

TEST(UniversalMergeLenientDataset, EveryFilePlusACopyWithA00MotionIdentifier) {
  const auto dir = test::dataset_dir();
  if (!dir) GTEST_SKIP() << "FOON_DATASET_DIR not set";
  ASSERT_TRUE(std::filesystem::is_directory(*dir)) << "FOON_DATASET_DIR=" << dir->string();
  const auto files = test::dataset_files(*dir);
  ASSERT_FALSE(files.empty()) << "no *.txt in " << dir->string();
  std::vector<FoonGraph> graphs;
  for (const auto& file : files) graphs.push_back(read_lenient(file));
  const FoonGraph dataset = merge_universal(graphs);

  // The copy writes its first motion identifier `0` as `00` (the dataset has CRLF lines).
  std::string text = test::read_text(files.front());
  std::size_t flag = text.find("\t0");
  while (flag != std::string::npos && flag + 2 < text.size() && text[flag + 2] != '\r' &&
         text[flag + 2] != '\n')
    flag = text.find("\t0", flag + 1);
  ASSERT_NE(flag, std::string::npos);
  text.replace(flag, 2, "\t00");
  const auto copy = test::temp_dir("merge_lenient_dataset") / files.front().filename();
  test::write_text(copy, text);
  EXPECT_THROW(read_foon_file(copy), ParseError);
  ReadReport report;
  graphs.push_back(read_lenient(copy, &report));
  ASSERT_EQ(report.normalized.size(), 1u);
  EXPECT_EQ(graphs.back(), graphs.front());

  std::vector<MergeUnitLeftOut> left_out;
  const FoonGraph merged = merge_universal(graphs, &left_out);
  EXPECT_TRUE(left_out.empty());
  EXPECT_EQ(merged, dataset);
  EXPECT_GT(merged.units().size(), 1000u);
}

}  // namespace
}  // namespace foon
