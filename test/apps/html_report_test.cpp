// foon_exec's HTML report, scene snapshots and video (apps/foon_exec/
// html_report.hpp, scene_snapshot.hpp, run_video.hpp), run in-process on the
// hand-made run directory test/data/apps/report_fixture/run (see its
// generate.py): three bullet trials, one successful with every file, one that
// fails at step 2, one that fails in macro planning.
#include <cairo.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

#include "foon/error.hpp"
#include "html_report.hpp"
#include "run_output.hpp"
#include "run_video.hpp"
#include "scene_snapshot.hpp"
#include "support/run_program.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path kFixture = fs::path(FOON_TEST_DATA_DIR) / "apps" / "report_fixture" / "run";

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos;
       at = text.find(what, at + what.size()))
    ++n;
  return n;
}

void write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

/// Tags of an XML fragment balance (start tags closed in order; "<x/>" closes
/// itself). Returns "" when they do, else what is wrong.
std::string unbalanced_tags(const std::string& xml) {
  std::vector<std::string> open;
  for (std::size_t at = xml.find('<'); at != std::string::npos; at = xml.find('<', at + 1)) {
    const std::size_t end = xml.find('>', at);
    if (end == std::string::npos) return "unterminated tag at " + std::to_string(at);
    const std::string tag = xml.substr(at + 1, end - at - 1);
    if (tag.empty() || tag[0] == '!' || tag[0] == '?') continue;
    if (tag[0] == '/') {
      const std::string name = tag.substr(1);
      if (open.empty() || open.back() != name)
        return "</" + name + "> closes " +
               (open.empty() ? std::string("nothing") : "<" + open.back() + ">");
      open.pop_back();
    } else if (tag.back() != '/') {
      open.push_back(tag.substr(0, tag.find_first_of(" \n\t")));
    }
  }
  return open.empty() ? "" : "<" + open.back() + "> is not closed";
}

std::vector<std::string> svg_elements(const std::string& page) {
  std::vector<std::string> out;
  for (std::size_t at = page.find("<svg"); at != std::string::npos;
       at = page.find("<svg", at + 1)) {
    const std::size_t end = page.find("</svg>", at);
    if (end == std::string::npos) break;
    out.push_back(page.substr(at, end + 6 - at));
  }
  return out;
}

/// The parsed <script id="replay-data"> of a page.
json replay_json(const std::string& page) {
  const std::size_t start = page.find("<script type=\"application/json\" id=\"replay-data\">");
  if (start == std::string::npos) return json();
  const std::size_t body = page.find('>', start) + 1;
  return json::parse(page.substr(body, page.find("</script>", body) - body));
}

struct DecodedPng {
  int width = 0, height = 0;
  std::vector<std::uint32_t> pixels;  ///< ARGB
};

DecodedPng decode_png(const std::vector<unsigned char>& bytes) {
  struct Reader {
    const std::vector<unsigned char>* bytes;
    std::size_t at = 0;
  } reader{&bytes};
  auto read = [](void* closure, unsigned char* data, unsigned int length) -> cairo_status_t {
    auto* r = static_cast<Reader*>(closure);
    if (r->at + length > r->bytes->size()) return CAIRO_STATUS_READ_ERROR;
    std::copy(r->bytes->begin() + static_cast<std::ptrdiff_t>(r->at),
              r->bytes->begin() + static_cast<std::ptrdiff_t>(r->at + length), data);
    r->at += length;
    return CAIRO_STATUS_SUCCESS;
  };
  cairo_surface_t* surface = cairo_image_surface_create_from_png_stream(read, &reader);
  DecodedPng png;
  if (cairo_surface_status(surface) == CAIRO_STATUS_SUCCESS) {
    cairo_surface_t* argb =
        cairo_image_surface_create(CAIRO_FORMAT_ARGB32, cairo_image_surface_get_width(surface),
                                   cairo_image_surface_get_height(surface));
    cairo_t* cr = cairo_create(argb);
    cairo_set_source_surface(cr, surface, 0, 0);
    cairo_paint(cr);
    cairo_destroy(cr);
    cairo_surface_flush(argb);
    png.width = cairo_image_surface_get_width(argb);
    png.height = cairo_image_surface_get_height(argb);
    const int stride = cairo_image_surface_get_stride(argb);
    const unsigned char* data = cairo_image_surface_get_data(argb);
    for (int y = 0; y < png.height; ++y)
      for (int x = 0; x < png.width; ++x)
        png.pixels.push_back(*reinterpret_cast<const std::uint32_t*>(data + y * stride + 4 * x));
    cairo_surface_destroy(argb);
  }
  cairo_surface_destroy(surface);
  return png;
}

bool has_png_signature(const std::vector<unsigned char>& bytes) {
  static const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  return bytes.size() > 8 && std::equal(signature, signature + 8, bytes.begin());
}

std::vector<unsigned char> slurp_bytes(const fs::path& file) {
  const std::string text = foon::test::slurp(file);
  return std::vector<unsigned char>(text.begin(), text.end());
}

/// Pixels drawn in the red of a body that is not upright.
std::size_t red_pixels(const DecodedPng& png) {
  std::size_t n = 0;
  for (std::uint32_t p : png.pixels) {
    const int r = (p >> 16) & 0xFF, g = (p >> 8) & 0xFF, b = p & 0xFF;
    n += r > 140 && g < 60 && b < 60 ? 1 : 0;
  }
  return n;
}

class HtmlReportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("foon_html_report_test_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    run_ = dir_ / "run";
    fs::copy(kFixture, run_, fs::copy_options::recursive);
    ::setenv("FOON_DATA_ROOT", FOON_SOURCE_DIR, 1);
  }
  void TearDown() override {
    ::unsetenv("FOON_DATA_ROOT");
    fs::remove_all(dir_);
  }

  std::string report() const { return foon::test::slurp(run_ / "report.html"); }

  fs::path dir_, run_;
};

TEST_F(HtmlReportTest, WritesOneSelfContainedPageWithEverySection) {
  foon_exec::write_html_report(run_);
  ASSERT_TRUE(fs::is_regular_file(run_ / "report.html"));
  const std::string page = report();
  EXPECT_LT(page.size(), 5u * 1024 * 1024);
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);

  // Nothing is loaded from the network.
  const std::regex remote(R"((src|href)\s*=\s*["']?\s*(https?:)?//)", std::regex::icase);
  EXPECT_FALSE(std::regex_search(page, remote));
  EXPECT_EQ(page.find("url(http"), std::string::npos);
  EXPECT_EQ(page.find("<link"), std::string::npos);
  EXPECT_EQ(page.find("<script src"), std::string::npos);

  for (const std::string id : {"success-table",
                               "foon-graph",
                               "foon-graph-svg",
                               "macro-plan",
                               "macro-plan-7",
                               "macro-plan-8",
                               "macro-plan-9",
                               "planning-time-plot",
                               "planning-time-plot-7",
                               "planning-time-plot-8",
                               "joint-plot",
                               "joint-plot-7",
                               "joint-plot-8",
                               "snapshots",
                               "snapshots-7",
                               "snapshots-8",
                               "replay",
                               "replay-canvas",
                               "replay-play",
                               "replay-slider",
                               "replay-time",
                               "replay-trial",
                               "replay-data"})
    EXPECT_EQ(count(page, "id=\"" + id + "\""), 1u) << id;

  // One snapshot per recorded scene file: trial 7 before and after its 3 steps,
  // trial 8 both sides of step 1 and the side before the step it failed in.
  EXPECT_EQ(count(page, "<img class=\"snapshot\""), 9u);
  for (int step = 1; step <= 3; ++step)
    for (const std::string side : {"before", "after"})
      EXPECT_EQ(
          count(page, "data-step=\"" + std::to_string(step) + "\" data-side=\"" + side + "\""),
          step == 1                       ? 2u
          : step == 2 && side == "before" ? 2u
                                          : 1u)
          << step << " " << side;
  EXPECT_EQ(count(page, "src=\"data:image/png;base64,iVBORw0KGgo"),
            9u);  // base64 of the PNG signature
  EXPECT_NE(page.find("no scene_2_after.json"), std::string::npos);

  // The plans: every step's micro plan, the failure and the step never reached.
  EXPECT_NE(page.find("(pour bottle_vodka drinking_glass vodka)"), std::string::npos);
  EXPECT_NE(page.find("failed: object knocked off: bottle_vodka lies on its side"),
            std::string::npos);
  EXPECT_NE(page.find("macro planning: no plan found"), std::string::npos);
  EXPECT_EQ(count(page, "<tr class=\"not-reached\">"), 1u);
  EXPECT_NE(page.find("+ (mixed drinking_glass)"), std::string::npos);
  EXPECT_NE(
      page.find(
          "micro level, step 2: grasp missed &rarr; replanned (cup_ice slipped; picked again)"),
      std::string::npos);

  // The FOON of data/recipes/bloody_mary.txt: 9 functional units, one box each.
  EXPECT_EQ(count(page, "<g class=\"motion-node\">"), 9u);

  // The figures are well-formed: graph, 2 bar charts (trial 9 planned no step), 2 joint plots.
  const auto svgs = svg_elements(page);
  EXPECT_EQ(count(page, "<svg"), count(page, "</svg>"));
  EXPECT_EQ(svgs.size(), 5u);
  for (const auto& svg : svgs) EXPECT_EQ(unbalanced_tags(svg), "") << svg.substr(0, 120);
  // 7 joint series per joint plot.
  EXPECT_EQ(count(page, "<polyline"), 14u);

  // The replay holds both bullet trials' frames (every 10 Hz sample), each a
  // list of groups of primitives drawn by draw_scene (stored once each).
  const json replays = replay_json(page);
  ASSERT_EQ(replays.size(), 2u);
  EXPECT_EQ(replays[0]["seed"], 7);
  EXPECT_EQ(replays[0]["frames"].size(), 61u);  // 0 .. 6 s at 10 Hz
  EXPECT_EQ(replays[0]["width_px"], 640);
  const json& groups = replays[0]["groups"];
  for (const auto& frame : replays[0]["frames"]) {
    ASSERT_GT(frame.size(), 1u);
    for (std::size_t k = 1; k < frame.size(); ++k)
      ASSERT_LT(frame[k].get<std::size_t>(), groups.size());
  }
  // Objects at rest are drawn by the same group in every frame: far fewer groups than drawings.
  EXPECT_LT(groups.size(), replays[0]["frames"].size() * replays[0]["frames"][0].size() / 2);
  // The primitives of a frame name every object (its label) and its time (the caption).
  std::string first_texts;
  for (std::size_t k = 1; k < replays[0]["frames"][0].size(); ++k)
    for (const auto& item : groups[replays[0]["frames"][0][k].get<std::size_t>()])
      if (item[0] == "t") first_texts += item[3].get<std::string>() + "|";
  for (const std::string name :
       {"drinking_glass", "bottle_vodka", "cup_ice", "knife", "seed 7  t = 0.0 s"})
    EXPECT_NE(first_texts.find(name), std::string::npos) << name << " in " << first_texts;

  // No big string literal in the code: the page's HTML, CSS and JavaScript are
  // files in the tree, embedded at build time, and appear whole in the page.
  for (const std::string part : {"report.css", "report.js"}) {
    const std::string text =
        foon::test::slurp(fs::path(FOON_SOURCE_DIR) / "apps" / "foon_exec" / "report" / part);
    EXPECT_NE(page.find(text), std::string::npos) << part;
  }
  EXPECT_EQ(page.find("<!--@"), std::string::npos);  // every marker of report.html.in filled

  // Written atomically: no temporary file is left next to it.
  for (const auto& entry : fs::directory_iterator(run_))
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
}

TEST_F(HtmlReportTest, MissingResultsJsonIsAnErrorNamingIt) {
  fs::remove(run_ / "results.json");
  try {
    foon_exec::write_html_report(run_);
    FAIL() << "no error";
  } catch (const foon::Error& e) {
    EXPECT_NE(std::string(e.what()).find("results.json"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(run_ / "report.html"));
  EXPECT_THROW(foon_exec::write_html_report(dir_ / "no_such_run"), foon::IoError);
}

TEST_F(HtmlReportTest, MalformedTrialJsonNamesFileLineAndColumn) {
  write_file(run_ / "trial_8" / "trial.json", "{\n  \"seed\": 8,\n  success: false\n}\n");
  try {
    foon_exec::write_html_report(run_);
    FAIL() << "no error";
  } catch (const foon::ParseError& e) {
    EXPECT_NE(e.file().find("trial_8/trial.json"), std::string::npos) << e.what();
    EXPECT_EQ(e.line(), 3u) << e.what();
    EXPECT_EQ(e.column(), 3u) << e.what();
  }
  EXPECT_FALSE(fs::exists(run_ / "report.html"));
  // A trial folder without its trial.json (a run that was killed) is an error too.
  fs::remove(run_ / "trial_8" / "trial.json");
  try {
    foon_exec::write_html_report(run_);
    FAIL() << "no error";
  } catch (const foon::IoError& e) {
    EXPECT_NE(std::string(e.what()).find("trial_8/trial.json"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(run_ / "report.html"));
}

TEST_F(HtmlReportTest, MissingOrMistypedFieldsAreInputErrorsNamingFileAndField) {
  json results = json::parse(foon::test::slurp(run_ / "results.json"));
  results["trials"][1].erase("success");
  write_file(run_ / "results.json", results.dump());
  try {
    foon_exec::write_html_report(run_);
    FAIL() << "no error";
  } catch (const foon::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("results.json: missing field \"trials[1].success\""),
              std::string::npos)
        << e.what();
  }
  json trial = json::parse(foon::test::slurp(run_ / "trial_7" / "trial.json"));
  trial["steps"][0]["planning_s"] = "fast";
  write_file(run_ / "trial_7" / "trial.json", trial.dump());
  EXPECT_THROW(foon_exec::read_trial_json(run_ / "trial_7" / "trial.json"), foon::InputError);
  write_file(run_ / "trial_7" / "trajectory.csv", "t_s,step,a1_rad\n0,1,0.5\n");
  try {
    foon_exec::read_trajectory_csv(run_ / "trial_7" / "trajectory.csv");
    FAIL() << "no error";
  } catch (const foon::ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("no column \"a2_rad\""), std::string::npos) << e.what();
  }
  write_file(run_ / "trial_7" / "poses.csv",
             "t_s,body,x_m,y_m,z_m,qw,qx,qy,qz\n0,cup,0,0,0,1,0,0,0\n0.1,cup,x,0,0,1,0,0,0\n");
  try {
    foon_exec::read_poses_csv(run_ / "trial_7" / "poses.csv");
    FAIL() << "no error";
  } catch (const foon::ParseError& e) {
    EXPECT_EQ(e.line(), 3u) << e.what();
    EXPECT_NE(std::string(e.what()).find("x_m"), std::string::npos) << e.what();
  }
}

TEST_F(HtmlReportTest, SymbolicRunSaysWhatIsMissing) {
  // A symbolic run: trial.json and the perceived atoms only.
  for (const auto& entry : fs::directory_iterator(run_ / "trial_7")) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("scene_", 0) == 0 || (name.size() > 4 && name.substr(name.size() - 4) == ".csv"))
      fs::remove(entry.path());
  }
  fs::remove_all(run_ / "trial_8");
  fs::remove_all(run_ / "trial_9");
  json results = json::parse(foon::test::slurp(run_ / "results.json"));
  results["mode"] = "symbolic";
  results["trials"] = json::array({results["trials"][0]});
  write_file(run_ / "results.json", results.dump());

  foon_exec::write_html_report(run_);
  const std::string page = report();
  EXPECT_EQ(count(page, "<img class=\"snapshot\""), 0u);
  EXPECT_NE(page.find("no trajectory.csv"), std::string::npos);
  EXPECT_NE(page.find("Nothing to replay"), std::string::npos);
  EXPECT_NE(page.find("id=\"planning-time-plot-7\""), std::string::npos);
  EXPECT_EQ(page.find("id=\"replay-canvas\""), std::string::npos);
  EXPECT_EQ(page.find("id=\"joint-plot-7\""), std::string::npos);
}

TEST_F(HtmlReportTest, RecipeNotFoundIsANoteNotACrash) {
  json results = json::parse(foon::test::slurp(run_ / "results.json"));
  results["recipe"] = "no_such_recipe";
  write_file(run_ / "results.json", results.dump());
  foon_exec::write_html_report(run_);
  const std::string page = report();
  EXPECT_NE(page.find("No recipe file data/recipes/no_such_recipe.txt"), std::string::npos);
  EXPECT_EQ(page.find("id=\"foon-graph-svg\""), std::string::npos);
  EXPECT_NE(page.find("id=\"foon-graph\""), std::string::npos);
}

// A recipe given as a path (--recipe path/to/file.txt): its name is the file's
// stem, which data/recipes/ need not hold; the report draws the file the run
// recorded (results.json "recipe_file", else trial.json's), and falls back to
// the name only when the recorded file is gone.
TEST_F(HtmlReportTest, RecipeGivenAsAPathIsDrawnFromTheRecordedFile) {
  const fs::path elsewhere = dir_ / "my recipes" / "my_drink.txt";
  fs::create_directories(elsewhere.parent_path());
  fs::copy_file(fs::path(FOON_SOURCE_DIR) / "data" / "recipes" / "bloody_mary.txt", elsewhere);
  json results = json::parse(foon::test::slurp(run_ / "results.json"));
  results["recipe"] = "my_drink";
  results["recipe_file"] = elsewhere.string();
  write_file(run_ / "results.json", results.dump());
  foon_exec::write_html_report(run_);
  std::string page = report();
  EXPECT_NE(page.find("id=\"foon-graph-svg\""), std::string::npos);
  EXPECT_EQ(count(page, "<g class=\"motion-node\">"), 9u);
  EXPECT_NE(page.find("my_drink.txt: 9 functional units"), std::string::npos);

  // Recorded by the trials only.
  results.erase("recipe_file");
  write_file(run_ / "results.json", results.dump());
  json trial = json::parse(foon::test::slurp(run_ / "trial_7" / "trial.json"));
  trial["recipe_file"] = elsewhere.string();
  write_file(run_ / "trial_7" / "trial.json", trial.dump());
  foon_exec::write_html_report(run_);
  EXPECT_EQ(count(report(), "<g class=\"motion-node\">"), 9u);

  // The recorded file is gone: the name is looked up (and here not found: a note).
  fs::remove(elsewhere);
  foon_exec::write_html_report(run_);
  page = report();
  EXPECT_EQ(page.find("id=\"foon-graph-svg\""), std::string::npos);
  EXPECT_NE(page.find("is gone, and no recipe file data/recipes/my_drink.txt was found"),
            std::string::npos);
  results["recipe"] = "bloody_mary";
  write_file(run_ / "results.json", results.dump());
  foon_exec::write_html_report(run_);
  EXPECT_EQ(count(report(), "<g class=\"motion-node\">"), 9u);
}

#ifdef FOON_EXEC_PATH
// End to end: the run records the recipe file it was given, the report draws it.
TEST_F(HtmlReportTest, FoonExecWithARecipePathReportsItsGraph) {
  const fs::path recipe = dir_ / "my_drink.txt";
  fs::copy_file(fs::path(FOON_SOURCE_DIR) / "data" / "recipes" / "bloody_mary.txt", recipe);
  const fs::path out = dir_ / "out";
  const auto r = foon::test::run_program(
      FOON_EXEC_PATH,
      "--recipe '" + recipe.string() + "' --scene '" + FOON_SOURCE_DIR +
          "/data/scenes/bloody_mary.yaml' --symbolic --trials 1 --quiet --out '" + out.string() +
          "' --report",
      dir_);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json results = json::parse(foon::test::slurp(out / "results.json"));
  EXPECT_EQ(results["recipe"], "my_drink");
  EXPECT_EQ(results["recipe_file"], fs::absolute(recipe).lexically_normal().string());
  const std::string page = foon::test::slurp(out / "report.html");
  EXPECT_NE(page.find("id=\"foon-graph-svg\""), std::string::npos);
  EXPECT_EQ(count(page, "<g class=\"motion-node\">"), 9u);
}
#endif

// Knocked objects: the run's rate in the summary, each trial's count, and per
// step the objects that moved more than 2 cm though no micro action of the
// step names them (or the names trial.json records for the step).
TEST_F(HtmlReportTest, KnockedObjectsAreShownInTheSummaryPerTrialAndPerStep) {
  json results = json::parse(foon::test::slurp(run_ / "results.json"));
  results["trials"][0]["knocked"] = 0;
  results["trials"][1]["knocked"] = 2;
  results["trials"][2]["knocked"] = 1;
  results["summary"]["knocked_per_100_trials"] = 100.0;
  write_file(run_ / "results.json", results.dump());
  // Step 1 of trial 7 (pour vodka) also pushes the knife 5 cm; step 2 records its own names.
  json after = json::parse(foon::test::slurp(run_ / "trial_7" / "scene_1_after.json"));
  for (auto& o : after["objects"])
    if (o["name"] == "knife") o["position_m"][1] = o["position_m"][1].get<double>() + 0.05;
  write_file(run_ / "trial_7" / "scene_1_after.json", after.dump());
  // Step 3 moves nothing it does not name.
  fs::copy_file(run_ / "trial_7" / "scene_3_before.json", run_ / "trial_7" / "scene_3_after.json",
                fs::copy_options::overwrite_existing);
  json trial = json::parse(foon::test::slurp(run_ / "trial_7" / "trial.json"));
  trial["steps"][1]["knocked"] = {"cup_ice"};
  write_file(run_ / "trial_7" / "trial.json", trial.dump());

  foon_exec::write_html_report(run_);
  const std::string page = report();
  EXPECT_NE(page.find("knocked objects: 100.0 per 100 trials"), std::string::npos);
  EXPECT_NE(page.find("<th>knocked</th>"), std::string::npos);
  EXPECT_NE(page.find("id=\"knocked-8\">knocked objects: 2 "), std::string::npos);
  const auto row = [&](int seed, int step) {
    const std::size_t at =
        page.find("id=\"step-" + std::to_string(seed) + "-" + std::to_string(step) + "\"");
    return at == std::string::npos ? std::string() : page.substr(at, page.find("</tr>", at) - at);
  };
  EXPECT_NE(row(7, 1).find("<td class=\"knocked\">knife</td>"), std::string::npos) << row(7, 1);
  EXPECT_NE(row(7, 2).find("<td class=\"knocked\">cup_ice</td>"), std::string::npos) << row(7, 2);
  EXPECT_NE(row(7, 3).find("<td class=\"knocked\">none</td>"), std::string::npos) << row(7, 3);
  EXPECT_NE(row(8, 2).find("<td class=\"knocked\">-</td>"), std::string::npos)
      << row(8, 2);  // no after scene
}

TEST_F(HtmlReportTest, EachMicroActionShowsTheCandidatesItsSkillSearchRejected) {
  json trial = json::parse(foon::test::slurp(run_ / "trial_7" / "trial.json"));
  trial["steps"][0]["micro_actions"] =
      json::array({{{"action", "(pick-from-cell bottle_vodka cell_0_1)"},
                    {"success", true},
                    {"failure_kind", "none"},
                    {"reason", nullptr},
                    {"strategy", "more-clearance"},
                    {"rejected", json::array({{{"strategy", "checked"},
                                               {"candidate", "top grasp, yaw <90> deg"},
                                               {"reason", "link_5 touches cup_ice"},
                                               {"blocking_object", "cup_ice"}}})}},
                   {{"action", "(place-small bottle_vodka cell_0_1)"},
                    {"success", true},
                    {"failure_kind", "none"},
                    {"reason", nullptr},
                    {"strategy", nullptr},
                    {"rejected", json::array()}}});
  write_file(run_ / "trial_7" / "trial.json", trial.dump());
  foon_exec::write_html_report(run_);
  const std::string page = report();
  const std::size_t at = page.find("id=\"step-7-1\"");
  ASSERT_NE(at, std::string::npos);
  const std::string row = page.substr(at, page.find("</tr>", at) - at);
  EXPECT_NE(row.find("<ul class=\"skill-search\">"), std::string::npos) << row;
  EXPECT_NE(row.find("played under the strategy <b>more-clearance</b>"), std::string::npos) << row;
  EXPECT_NE(row.find("[checked] top grasp, yaw &lt;90&gt; deg: link_5 touches cup_ice"),
            std::string::npos)
      << row;
  const std::size_t list = row.find("<ul class=\"skill-search\">");
  const std::string search = list == std::string::npos
                                 ? std::string()
                                 : row.substr(list, row.find("</details>", list) - list);
  EXPECT_EQ(search.find("place-small"), std::string::npos)
      << "an action with nothing rejected is not listed: " << search;
  // A step without the key (an older run) shows no search.
  const std::size_t other = page.find("id=\"step-7-2\"");
  ASSERT_NE(other, std::string::npos);
  EXPECT_EQ(page.substr(other, page.find("</tr>", other) - other).find("skill-search"),
            std::string::npos);
}

class SceneSnapshotTest : public HtmlReportTest {
 protected:
  json scene() const {
    return json::parse(foon::test::slurp(run_ / "trial_7" / "scene_2_before.json"));
  }
};

TEST_F(SceneSnapshotTest, RendersAValidPngThatChangesWhenAnObjectMoves) {
  const json before = scene();
  json after = before;
  for (auto& object : after["objects"])
    if (object["name"] == "cup_ice")
      object["position_m"][1] = object["position_m"][1].get<double>() - 0.35;

  const auto png_before = foon_exec::render_snapshot_png(before, "before.json", "before");
  const auto png_again = foon_exec::render_snapshot_png(before, "before.json", "before");
  const auto png_after = foon_exec::render_snapshot_png(after, "after.json", "before");
  ASSERT_TRUE(has_png_signature(png_before));
  EXPECT_EQ(png_before, png_again);  // deterministic

  const DecodedPng a = decode_png(png_before), b = decode_png(png_after);
  ASSERT_EQ(a.width, 640);
  ASSERT_EQ(a.height, 480);
  ASSERT_EQ(b.width, 640);
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  std::size_t different = 0, drawn = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    different += a.pixels[i] != b.pixels[i] ? 1 : 0;
    drawn += (a.pixels[i] & 0xFFFFFF) != 0xFFFFFF ? 1 : 0;
  }
  EXPECT_GT(different, 300u);                 // the cup left one place and appeared at another
  EXPECT_LT(different, a.pixels.size() / 4);  // and nothing else changed much
  EXPECT_GT(drawn, a.pixels.size() / 20);     // table, objects and arm cover a good part of it

  const DecodedPng small =
      decode_png(foon_exec::render_snapshot_png(before, "before.json", "", 320, 240));
  EXPECT_EQ(small.width, 320);
  EXPECT_EQ(small.height, 240);
}

TEST_F(SceneSnapshotTest, ATippedObjectIsDrawnTippedAndInRed) {
  json upright = scene();
  json tipped = upright;
  for (auto& object : tipped["objects"])
    if (object["name"] == "bottle_vodka") {
      object["orientation_wxyz"] = {0.7071068, 0.7071068, 0.0, 0.0};
      object["upright"] = false;
    }
  const DecodedPng a = decode_png(foon_exec::render_snapshot_png(upright, "upright.json", ""));
  const DecodedPng b = decode_png(foon_exec::render_snapshot_png(tipped, "tipped.json", ""));
  EXPECT_EQ(red_pixels(a), 0u);
  EXPECT_GT(red_pixels(b), 100u);
  // Posed by its orientation: the same "upright" flag with the tipped pose still draws another
  // outline.
  tipped["objects"][1]["upright"] = true;
  const DecodedPng c = decode_png(foon_exec::render_snapshot_png(tipped, "tipped.json", ""));
  std::size_t different = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) different += a.pixels[i] != c.pixels[i] ? 1 : 0;
  EXPECT_GT(different, 300u);
}

TEST_F(SceneSnapshotTest, WritesAPngFileAndNamesBadFields) {
  const fs::path png = dir_ / "scene.png";
  foon_exec::write_snapshot_png(scene(), "scene_2_before.json", png, "step 2 before");
  const auto bytes = slurp_bytes(png);
  EXPECT_TRUE(has_png_signature(bytes));
  EXPECT_EQ(decode_png(bytes).width, 640);

  json bad = scene();
  bad["objects"][0]["shape"] = "cone";
  try {
    foon_exec::render_snapshot_png(bad, "scene_2_before.json", "");
    FAIL() << "no error";
  } catch (const foon::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("scene_2_before.json: objects[0].shape"),
              std::string::npos)
        << e.what();
  }
  bad = scene();
  bad["robot"]["links"][2]["position_m"] = {0.1, 0.2};
  EXPECT_THROW(foon_exec::render_snapshot_png(bad, "s.json", ""), foon::InputError);
}

void expect_inside_and_disjoint(const std::vector<foon_exec::LabelBox>& boxes, int width,
                                int height) {
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const auto& b = boxes[i];
    EXPECT_GE(b.x, 0.0) << i;
    EXPECT_GE(b.y, 0.0) << i;
    EXPECT_LE(b.x + b.width, width) << i;
    EXPECT_LE(b.y + b.height, height) << i;
    for (std::size_t j = 0; j < i; ++j) EXPECT_FALSE(b.overlaps(boxes[j])) << i << " and " << j;
  }
}

// Labels of objects close together with long names, and of objects at the
// image's edges: every box inside the image, no two overlapping, none over
// the caption, the text measured (a long name gets a wider box).
TEST_F(SceneSnapshotTest, LabelsNeitherOverlapNorLeaveTheImage) {
  json crowded = scene();
  crowded["objects"] = json::array();
  const std::vector<std::string> names = {
      "cutting_board", "cutting_board_2", "mixing_bowl",  "bottle_olive_oil",
      "cup_ice",       "drinking_glass",  "bottle_vodka", "knife"};
  for (std::size_t i = 0; i < names.size(); ++i)
    crowded["objects"].push_back(
        {{"name", names[i]},
         {"shape", "cylinder"},
         {"size_m", {0.05, 0.05, 0.06}},
         {"position_m", {0.01 * static_cast<double>(i % 3), 0.02 * static_cast<double>(i), 0.78}},
         {"orientation_wxyz", {1, 0, 0, 0}},
         {"upright", true}});
  // One at each far end of the table: their names would be cut at the image's edge.
  crowded["objects"].push_back({{"name", "cutting_board_at_the_left_edge"},
                                {"shape", "box"},
                                {"size_m", {0.1, 0.1, 0.02}},
                                {"position_m", {0.1, -0.66, 0.76}},
                                {"orientation_wxyz", {1, 0, 0, 0}}});
  crowded["objects"].push_back({{"name", "cutting_board_at_the_right_edge"},
                                {"shape", "box"},
                                {"size_m", {0.1, 0.1, 0.02}},
                                {"position_m", {-0.1, 0.66, 0.76}},
                                {"orientation_wxyz", {1, 0, 0, 0}}});
  for (const auto& [w, h] : std::vector<std::pair<int, int>>{{640, 480}, {320, 240}}) {
    const foon_exec::SnapshotScene parsed =
        foon_exec::parse_snapshot_scene(crowded, "crowded.json");
    const foon_exec::SnapshotCamera camera = foon_exec::snapshot_camera(parsed.table, w, h);
    const std::string caption = "step 2 before, t = 12.00 s";
    const auto labels = foon_exec::scene_labels(parsed, camera, caption);
    ASSERT_EQ(labels.size(), names.size() + 2);
    std::vector<foon_exec::LabelBox> boxes;
    for (const auto& l : labels) boxes.push_back(l.box);
    expect_inside_and_disjoint(boxes, w, h);
    // Clear of the caption (bold 14 px from x = 10, baseline 22).
    const foon_exec::LabelBox caption_area{10, 8, 180, 18};
    for (const auto& b : boxes) EXPECT_FALSE(b.overlaps(caption_area));
    std::map<std::string, double> width;
    for (const auto& l : labels) width[l.text] = l.box.width;
    EXPECT_GT(width["cutting_board"], width["knife"] * 1.8);
    EXPECT_GT(width["cutting_board_2"], width["cutting_board"]);
    // A label moved away from its object is joined to it by a leader line.
    std::size_t leaders = 0;
    for (const auto& l : labels) leaders += l.leader ? 1 : 0;
    EXPECT_GT(leaders, 0u);
  }
  // The layout alone: boxes that would all sit on one spot, and at the corners.
  const std::vector<Eigen::Vector2d> anchors = {{0, 0},     {0, 0},     {0, 0},  {200, 150},
                                                {200, 150}, {199, 151}, {0, 300}};
  const std::vector<Eigen::Vector2d> sizes(anchors.size(), Eigen::Vector2d(90, 16));
  expect_inside_and_disjoint(foon_exec::layout_label_boxes(anchors, sizes, 200, 300, {}), 200, 300);
}

// The robot stands on a pedestal from the floor up to its base, in the
// snapshots, the video and the replay (one drawing for all three).
TEST_F(SceneSnapshotTest, TheRobotStandsOnAPedestal) {
  const foon_exec::SnapshotScene parsed = foon_exec::parse_snapshot_scene(scene(), "scene.json");
  const auto pedestal = foon_exec::robot_pedestal(parsed);
  ASSERT_TRUE(pedestal.has_value());
  EXPECT_NEAR(pedestal->position_m.z(), 0.75 / 2, 1e-9);  // link_0 at z = 0.75
  EXPECT_NEAR(pedestal->size_m.z(), 0.75, 1e-9);
  EXPECT_NEAR(pedestal->position_m.x(), -0.495, 1e-9);
  // Drawn: the pixels under the base down to the floor change when it goes.
  const foon_exec::SnapshotCamera camera = foon_exec::snapshot_camera(parsed.table);
  foon_exec::SnapshotScene floating = parsed;
  for (auto& link : floating.robot_links)
    if (link.name == "link_0") link.name = "base_without_number";
  EXPECT_FALSE(foon_exec::robot_pedestal(floating).has_value());
  const DecodedPng with = decode_png(foon_exec::render_snapshot_png(parsed, camera, ""));
  const DecodedPng without = decode_png(foon_exec::render_snapshot_png(floating, camera, ""));
  const Eigen::Vector3d foot = camera.project(Eigen::Vector3d(-0.495, 0.0, 0.05));
  const Eigen::Vector3d top = camera.project(Eigen::Vector3d(-0.495, 0.0, 0.7));
  std::size_t changed = 0;
  for (int y = static_cast<int>(top.y()); y <= static_cast<int>(foot.y()); ++y) {
    const std::size_t at = static_cast<std::size_t>(y) * 640 + static_cast<std::size_t>(foot.x());
    changed += with.pixels[at] != without.pixels[at] ? 1 : 0;
  }
  EXPECT_GT(changed, static_cast<std::size_t>((foot.y() - top.y()) / 3))
      << "no pedestal under the base";
  // The replay draws the same primitives: the pedestal's colour is in its groups.
  foon_exec::write_html_report(run_);
  const json replays = replay_json(report());
  ASSERT_FALSE(replays.empty());
  const foon_exec::SceneDrawing drawing = foon_exec::draw_scene(parsed, camera, "");
  EXPECT_NE(replays[0]["groups"].dump().find(foon_exec::group_to_json(drawing.groups[1]).dump()),
            std::string::npos)
      << "the replay's table and pedestal differ from the snapshot's";
}

TEST_F(HtmlReportTest, VideoWithoutFfmpegSaysSoAndWritesNothing) {
  const std::string saved = std::getenv("PATH") ? std::getenv("PATH") : "";
  fs::create_directories(dir_ / "empty_bin");
  ::setenv("PATH", (dir_ / "empty_bin").c_str(), 1);
  try {
    foon_exec::write_video(run_, 7, dir_ / "trial.mp4");
    ::setenv("PATH", saved.c_str(), 1);
    FAIL() << "no error";
  } catch (const foon::Error& e) {
    ::setenv("PATH", saved.c_str(), 1);
    EXPECT_NE(std::string(e.what()).find("ffmpeg was not found on PATH"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(dir_ / "trial.mp4"));
  // A trial without poses cannot make a video, whether ffmpeg is there or not.
  EXPECT_THROW(foon_exec::write_video(run_, 9, dir_ / "trial.mp4"), foon::InputError);
  EXPECT_THROW(foon_exec::write_video(run_, 12, dir_ / "trial.mp4"), foon::InputError);
}

#ifdef FOON_FFMPEG_PATH
TEST_F(HtmlReportTest, VideoIsAnMp4OfEveryPoseSample) {
  const fs::path mp4 = dir_ / "trial_7.mp4";
  foon_exec::write_video(run_, 7, mp4);
  const std::string bytes = foon::test::slurp(mp4);
  ASSERT_GT(bytes.size(), 2000u);
  EXPECT_EQ(bytes.substr(4, 4), "ftyp");
  for (const auto& entry : fs::directory_iterator(dir_))
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
  const fs::path ffprobe = fs::path(FOON_FFMPEG_PATH).parent_path() / "ffprobe";
  if (fs::exists(ffprobe)) {
    const auto r =
        foon::test::run_program(ffprobe.string(),
                                "-v error -count_frames -select_streams v:0 -show_entries "
                                "stream=nb_read_frames,width,height -of csv=p=0 '" +
                                    mp4.string() + "'",
                                dir_);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, "640,480,61\n");  // 0 .. 6 s of poses at 10 Hz
  }
}
#endif

#ifdef FOON_CHROMIUM_PATH
TEST_F(HtmlReportTest, HeadlessChromiumRendersThePageAndRunsItsScript) {
  foon_exec::write_html_report(run_);
  const std::string url = "file://" + fs::absolute(run_ / "report.html").string();
  const fs::path shot = dir_ / "shot.png";
  const std::string common =
      "--headless --no-sandbox --disable-gpu --hide-scrollbars --user-data-dir='" +
      (dir_ / "profile").string() + "' --window-size=1200,900 ";
  const auto taken =
      foon::test::run_program("timeout",
                              "120 '" FOON_CHROMIUM_PATH "' " + common + "--screenshot='" +
                                  shot.string() + "' '" + url + "'",
                              dir_);
  ASSERT_EQ(taken.exit_code, 0) << taken.err;
  ASSERT_TRUE(fs::is_regular_file(shot)) << taken.err;
  const DecodedPng png = decode_png(slurp_bytes(shot));
  ASSERT_EQ(png.width, 1200);
  ASSERT_EQ(png.height, 900);
  std::size_t drawn = 0;
  for (std::uint32_t p : png.pixels) drawn += (p & 0xFFFFFF) != 0xFFFFFF ? 1 : 0;
  EXPECT_GT(drawn, png.pixels.size() / 50) << "the screenshot is blank";

  const auto dom = foon::test::run_program(
      "timeout", "120 '" FOON_CHROMIUM_PATH "' " + common + "--dump-dom '" + url + "'", dir_);
  ASSERT_EQ(dom.exit_code, 0) << dom.err;
  EXPECT_NE(dom.out.find("data-replay=\"ready\""), std::string::npos)
      << "the replay script did not finish";
  EXPECT_NE(dom.out.find("<span id=\"replay-time\">t = 0.0 s of 6.0 s"), std::string::npos);
  // The painter drew the first frame's primitives on the canvas.
  std::smatch painted;
  ASSERT_TRUE(std::regex_search(dom.out, painted, std::regex("data-painted=\"([0-9]+)\"")))
      << "nothing painted";
  const json replays = replay_json(report());
  std::size_t items = 0;
  for (std::size_t k = 1; k < replays[0]["frames"][0].size(); ++k)
    items += replays[0]["groups"][replays[0]["frames"][0][k].get<std::size_t>()].size();
  EXPECT_EQ(std::stoul(painted[1].str()), items);
  for (const std::string id :
       {"success-table", "foon-graph-svg", "macro-plan-7", "planning-time-plot-7", "joint-plot-7",
        "snapshots-7", "replay-canvas"})
    EXPECT_NE(dom.out.find("id=\"" + id + "\""), std::string::npos) << id;
  EXPECT_EQ(count(dom.out, "<img class=\"snapshot\""), 9u);
}
#endif

}  // namespace
