// Universal FOON: deduplication, order independence, losslessness, canonical form.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <random>
#include <set>

#include "foon/graph/foon_reader.hpp"
#include "foon/graph/foon_writer.hpp"
#include "foon/graph/universal_merge.hpp"
#include "test_support.hpp"

namespace foon {
namespace {

using test::data_path;

std::vector<FoonGraph> test_graphs() {
  std::vector<FoonGraph> graphs;
  for (const char* name : {"cocktail.txt", "cocktail_variant.txt", "format_variants.txt"})
    graphs.push_back(read_foon_file(data_path(name)));
  // A fourth graph: two cocktail units again, one with in-file duplicate.
  graphs.push_back(read_foon_string(
      "O70\tknife\t1\nS7\tclean\nO60\torange\t0\nS9\twhole\nM3\tslice\tAssumed\tAssumed\n"
      "O60\torange\t0\nS10\thalved\nO70\tknife\t1\nS8\tdirty\n//\n"
      "O60\torange\t0\nS9\twhole\nO70\tknife\t1\nS7\tclean\nM3\tslice\t0:01\t0:02\n"
      "O70\tknife\t0\nS8\tdirty\nO60\torange\t1\t5\nS10\thalved\n//\n"));
  return graphs;
}

std::set<std::string> unit_keys(const FoonGraph& g) {
  std::set<std::string> keys;
  for (const auto& u : g.units()) keys.insert(g.unit_key(u));
  return keys;
}

TEST(UniversalMerge, RemovesDuplicateNodesAndUnits) {
  const auto graphs = test_graphs();
  const FoonGraph merged = merge_universal(graphs);
  // 7 cocktail units + 1 new in the variant (garnish) + 6 format variants; the fourth
  // graph repeats the slice unit twice.
  EXPECT_EQ(merged.units().size(), 7u + 1u + 6u);
  std::set<std::string> expected_units;
  std::set<std::string> expected_nodes;
  for (const auto& g : graphs) {
    const auto keys = unit_keys(g);
    expected_units.insert(keys.begin(), keys.end());
    for (const auto& u : g.units())
      for (const auto* side : {&u.inputs, &u.outputs})
        for (const auto& o : *side) expected_nodes.insert(g.object(o.node).identity_key());
  }
  EXPECT_EQ(unit_keys(merged), expected_units);
  EXPECT_EQ(unit_keys(merged).size(), merged.units().size());  // no duplicates left
  std::set<std::string> nodes;
  for (const auto& n : merged.objects()) EXPECT_TRUE(nodes.insert(n.identity_key()).second);
  EXPECT_EQ(nodes, expected_nodes);
  EXPECT_EQ(merged.objects().size(), expected_nodes.size());
}

TEST(UniversalMerge, SourcesAreTheSortedUnion) {
  const FoonGraph merged = merge_universal(test_graphs());
  EXPECT_EQ(merged.sources(),
            (std::vector<std::string>{
                "https://example.org/screwdriver-take-2.mp4", "https://example.org/screwdriver.mp4",
                "https://example.org/second", "https://example.org/variants.mp4"}));
}

TEST(UniversalMerge, GoalMarksAreOred) {
  const FoonGraph merged = merge_universal(test_graphs());
  std::vector<std::string> goals;
  for (NodeIndex i : merged.goal_nodes()) {
    std::string text = merged.object(i).type;
    for (const auto& s : merged.object(i).states) text += "|" + s.name;
    goals.push_back(text);
  }
  std::sort(goals.begin(), goals.end());
  // mixed glass ('!' in cocktail), vodka glass ('!' in the variant), chilled cup.
  EXPECT_EQ(goals,
            (std::vector<std::string>{"drinking glass|contains", "drinking glass|contains|mixed",
                                      "measuring cup|contains|chilled"}));
}

TEST(UniversalMerge, KeepsTheDuplicateWithTheSmallestText) {
  const FoonGraph merged = merge_universal(test_graphs());
  std::map<std::string, std::vector<std::string>> times;
  for (const auto& u : merged.units()) {
    std::string t;
    for (const auto& x : u.motion.time) t += x + " ";
    times[u.motion.type].push_back(t);
  }
  EXPECT_EQ(times["pick-and-place"], std::vector<std::string>{"0:04 0:09 "});  // from the variant
  EXPECT_EQ(times["slice"],
            std::vector<std::string>{"0:01 0:02 "});  // "O60\torange" < "O70\tknife"
  // The vodka pour: the cocktail version (bottle first: "O30" < "O31") wins.
  std::vector<std::string> pours = times["pour"];
  std::sort(pours.begin(), pours.end());
  EXPECT_EQ(pours,
            (std::vector<std::string>{"0:20 0:30 ", "1:00 1:10 ", "1:10 1:20 ", "<Assumed> "}));
}

TEST(UniversalMerge, UnitsInCanonicalOrderAndNodesByFirstAppearance) {
  const FoonGraph merged = merge_universal(test_graphs());
  std::vector<std::string> texts;
  for (const auto& u : merged.units()) texts.push_back(write_foon_unit(merged, u));
  EXPECT_TRUE(std::is_sorted(texts.begin(), texts.end()));
  NodeIndex next = 0;
  for (const auto& u : merged.units())
    for (const auto* side : {&u.inputs, &u.outputs})
      for (const auto& o : *side) {
        EXPECT_LE(o.node, next);
        if (o.node == next) ++next;
      }
  EXPECT_EQ(next, merged.objects().size());
}

TEST(UniversalMerge, IsLossless) {
  const FoonGraph merged = merge_universal(test_graphs());
  const std::string text = write_foon_string(merged);
  EXPECT_EQ(read_foon_string(text), merged);
  // Merging again changes nothing.
  EXPECT_EQ(merge_universal({merged}), merged);
  EXPECT_EQ(write_foon_string(merge_universal({merged, merged})), text);
}

TEST(UniversalMerge, OrderIndependentOverAllPermutations) {
  std::vector<FoonGraph> graphs = test_graphs();
  const std::string reference = write_foon_string(merge_universal(graphs));
  std::vector<std::size_t> order(graphs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  int permutations = 0;
  do {
    std::vector<FoonGraph> permuted;
    for (std::size_t i : order) permuted.push_back(graphs[i]);
    EXPECT_EQ(write_foon_string(merge_universal(permuted)), reference);
    ++permutations;
  } while (std::next_permutation(order.begin(), order.end()));
  EXPECT_EQ(permutations, 24);
}

TEST(UniversalMerge, IndependentOfUnitOrderAndWrittenOrderInsideFiles) {
  // The same units, written with states, ingredients and units in another order.
  const FoonGraph a = read_foon_string(
      "O1\tbowl\t0\nS1\tempty\nS2\tclean\nM1\tpour\nO1\tbowl\t0\nS3\tcontains\t{salt,sugar}\n//\n"
      "O1\tbowl\t0\nS3\tcontains\t{salt,sugar}\nM2\tmix\nO1\tbowl\t0\nS4\tcontains\t{mixture}\n//"
      "\n");
  const FoonGraph b = read_foon_string(
      "O1\tbowl\t0\nS3\tcontains\t{sugar,salt}\nM2\tmix\nO1\tbowl\t0\nS4\tcontains\t{mixture}\n//\n"
      "O1\tbowl\t0\nS2\tclean\nS1\tempty\nM1\tpour\nO1\tbowl\t0\nS3\tcontains\t{sugar,salt}\n//\n");
  EXPECT_EQ(write_foon_string(merge_universal({a, b})), write_foon_string(merge_universal({b, a})));
  EXPECT_EQ(merge_universal({a, b}).units().size(), 2u);
  EXPECT_EQ(merge_universal({a, b}).objects().size(), 3u);
  EXPECT_TRUE(equivalent(merge_universal({a}), merge_universal({b})));
}

TEST(UniversalMerge, EmptyInputs) {
  EXPECT_EQ(merge_universal({}), FoonGraph());
  EXPECT_EQ(merge_universal({FoonGraph(), FoonGraph()}), FoonGraph());
}

// ---- the public dataset (FOON_DATASET_DIR) -----------------------------------------

TEST(FoonDataset, MergeOfAllFilesIsOrderIndependentAndLossless) {
  const auto dir = test::dataset_dir();
  if (!dir) GTEST_SKIP() << "FOON_DATASET_DIR not set";
  ASSERT_TRUE(std::filesystem::is_directory(*dir)) << "FOON_DATASET_DIR=" << dir->string();
  const auto files = test::dataset_files(*dir);
  ASSERT_FALSE(files.empty());

  const auto start = std::chrono::steady_clock::now();
  std::vector<FoonGraph> graphs;
  for (const auto& file : files) graphs.push_back(test::read_dataset_file(file));
  const FoonGraph merged = merge_universal(graphs);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  std::size_t total_units = 0;
  std::set<std::string> keys;
  for (const auto& g : graphs) {
    total_units += g.units().size();
    const auto k = unit_keys(g);
    keys.insert(k.begin(), k.end());
  }
  EXPECT_EQ(merged.units().size(), keys.size());
  EXPECT_LT(merged.units().size(), total_units);
  std::cout << "[ dataset  ] " << files.size() << " files, " << total_units << " units -> merged "
            << merged.units().size() << " units, " << merged.objects().size() << " object nodes, "
            << merged.sources().size() << " sources; read+merge " << seconds * 1000 << " ms\n";
  RecordProperty("merged_units", static_cast<int>(merged.units().size()));
  RecordProperty("merged_objects", static_cast<int>(merged.objects().size()));
  RecordProperty("read_merge_ms", static_cast<int>(seconds * 1000));
  // The speed target (< 0.5 s) is measured by bench/macro_pipeline_bench.cpp, not asserted here.

  const std::string text = write_foon_string(merged);
  EXPECT_EQ(read_foon_string(text, "merged"), merged);
  std::mt19937 rng(86);
  for (int shuffle = 0; shuffle < 4; ++shuffle) {
    std::shuffle(graphs.begin(), graphs.end(), rng);
    EXPECT_EQ(write_foon_string(merge_universal(graphs)), text) << "shuffle " << shuffle;
  }
}

}  // namespace
}  // namespace foon
