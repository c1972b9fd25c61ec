// The alias table (foon/planning/fast_downward_aliases.hpp) is the installed
// driver's driver/aliases.py: same names, same arguments once the driver's
// whitespace removal is applied, same portfolios.
#include "foon/planning/fast_downward_aliases.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "foon/planning/fast_downward_planner.hpp"

namespace {

namespace fs = std::filesystem;

/// <venv>/bin/python of the virtual environment the built-in driver is in.
fs::path venv_python(const fs::path& driver) {
  std::error_code ec;
  for (fs::path dir = fs::canonical(driver, ec).parent_path(); !ec && dir.has_relative_path();
       dir = dir.parent_path()) {
    if (fs::exists(dir / "pyvenv.cfg", ec)) return dir / "bin" / "python";
  }
  return {};
}

std::string run(const std::string& command) {
  std::string out;
  FILE* p = ::popen(command.c_str(), "r");
  if (p == nullptr) return out;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  ::pclose(p);
  return out;
}

TEST(FastDownwardAliases, TableIsTheInstalledDriversAliasesPy) {
  const fs::path driver = foon::FastDownwardPlanner().resolved_driver();
  const fs::path python = venv_python(driver);
  ASSERT_FALSE(python.empty())
      << "Fast Downward's driver (" << driver
      << ") is needed by this test, in its virtual environment: run scripts/setup.sh";
  const std::string script =
      "import json, sys\n"
      "sys.path.insert(0, sys.argv[1])\n"
      "from driver import aliases\n"
      "print(json.dumps({'aliases': {k: [x.replace(' ', '').replace('\\n', '') for x in v]\n"
      "                              for k, v in aliases.ALIASES.items()},\n"
      "                  'portfolios': sorted(aliases.PORTFOLIOS)}))\n";
  const fs::path script_file =
      fs::temp_directory_path() / ("foon_aliases_" + std::to_string(::getpid()) + ".py");
  std::ofstream(script_file) << script;
  const std::string out = run("'" + python.string() + "' '" + script_file.string() + "' '" +
                              driver.parent_path().string() + "'");
  fs::remove(script_file);
  const nlohmann::json j = nlohmann::json::parse(out, nullptr, false);
  ASSERT_FALSE(j.is_discarded()) << "not JSON: " << out;

  std::vector<std::string> names;
  for (const auto& [name, args] : j["aliases"].items()) {
    names.push_back(name);
    SCOPED_TRACE(name);
    const auto ours = foon::fast_downward_alias_arguments(name);
    ASSERT_TRUE(ours.has_value());
    EXPECT_EQ(*ours, args.get<std::vector<std::string>>());
    EXPECT_FALSE(foon::is_fast_downward_portfolio(name));
  }
  std::sort(names.begin(), names.end());
  EXPECT_EQ(foon::fast_downward_alias_names(), names);
  EXPECT_EQ(foon::fast_downward_portfolio_names(), j["portfolios"].get<std::vector<std::string>>());
  for (const std::string& p : foon::fast_downward_portfolio_names()) {
    EXPECT_TRUE(foon::is_fast_downward_portfolio(p)) << p;
    EXPECT_FALSE(foon::fast_downward_alias_arguments(p).has_value()) << p;
  }
}

TEST(FastDownwardAliases, LamaFirstAndUnknownNames) {
  const auto lama = foon::fast_downward_alias_arguments("lama-first");
  ASSERT_TRUE(lama.has_value());
  ASSERT_EQ(lama->size(), 2u);
  EXPECT_EQ(lama->front(), "--search");
  EXPECT_EQ(lama->back().find(' '), std::string::npos);
  EXPECT_NE(lama->back().find(
                "lazy_greedy([hff,hlm],preferred=[hff,hlm],cost_type=one,reopen_closed=false)"),
            std::string::npos);
  EXPECT_FALSE(foon::fast_downward_alias_arguments("no-such-alias").has_value());
  EXPECT_FALSE(foon::fast_downward_alias_arguments("").has_value());
  EXPECT_FALSE(foon::is_fast_downward_portfolio("lama-first"));
}

}  // namespace
