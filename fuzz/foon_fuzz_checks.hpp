// The checks of fuzz/foon_reader_fuzz.cpp, shared with the regression test of
// the inputs the fuzzer found (test/graph/foon_fuzz_regression_test.cpp).
//
// check_foon_input(text), for any bytes:
// * read_foon_string (strict and lenient) and read_object_list_string throw
//   nothing but foon::ParseError, and its location names the source and a
//   line of the text (or the one after its last line);
// * what the strict reader accepts the lenient one reads to the same graph,
//   skipping nothing; the lenient reader gives one UnitSourceLines per unit
//   with an input and output line per object, all lines of the text;
// * a graph read is written (write_foon_string, which may refuse with
//   foon::InputError what the format cannot hold) and read back (strictly) to
//   the same graph, and writing that again gives the same text;
// * the universal FOON of such a graph does not depend on duplicates:
//   merge_universal({g, g}) == merge_universal({g}), and merging that again
//   changes nothing;
// * lint_foon on the lenient result throws nothing and names lines of the text.
// A failed check throws CheckFailure (the fuzzer lets it escape: a crash).
#pragma once

#include <algorithm>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "check_failure.hpp"
#include "foon/error.hpp"
#include "foon/graph/foon_graph.hpp"
#include "foon/graph/foon_lint.hpp"
#include "foon/graph/foon_reader.hpp"
#include "foon/graph/foon_writer.hpp"
#include "foon/graph/universal_merge.hpp"

namespace foon::fuzz {

/// How far a FOON input got.
struct FoonCheckReport {
  bool strict_read = false;   ///< read_foon_string accepted it
  bool lenient_read = false;  ///< the lenient reader accepted it
  bool written = false;       ///< the writer accepted the graph (and the round trip ran)
};

namespace foon_detail {

[[noreturn]] inline void fail(const char* what, const std::string& detail) {
  throw CheckFailure(std::string(what) + "\n" + detail);
}

/// Number of lines of `text` (a final line without '\n' counts; "" has 1).
inline std::size_t line_count(std::string_view text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1;
}

inline void check_location(const ParseError& e, const std::string& source, std::size_t lines,
                           const char* reader) {
  if (e.file() != source) {
    fail("a ParseError names another source", std::string(reader) + ": " + e.what());
  }
  if (e.line() > lines + 1) {
    fail("a ParseError names a line after the end of the text",
         std::string(reader) + ": " + e.what() + " (text has " + std::to_string(lines) + " lines)");
  }
  if (e.message().empty())
    fail("a ParseError without a message", std::string(reader) + ": " + e.what());
}

inline void check_line(std::size_t line, std::size_t lines, const char* what) {
  if (line == 0 || line > lines) {
    fail("a source line outside the text",
         std::string(what) + " " + std::to_string(line) + " of " + std::to_string(lines));
  }
}

inline void check_unit_lines(const FoonGraph& g, const std::vector<UnitSourceLines>& lines,
                             std::size_t text_lines) {
  if (lines.size() != g.units().size()) {
    fail("UnitSourceLines does not have one entry per unit",
         std::to_string(lines.size()) + " entries, " + std::to_string(g.units().size()) + " units");
  }
  for (std::size_t u = 0; u < lines.size(); ++u) {
    const UnitSourceLines& l = lines[u];
    const FunctionalUnit& unit = g.units()[u];
    if (l.inputs.size() != unit.inputs.size() || l.outputs.size() != unit.outputs.size()) {
      fail("UnitSourceLines has not one line per input and output", "unit " + std::to_string(u));
    }
    check_line(l.first, text_lines, "first line of a unit");
    check_line(l.motion, text_lines, "M line of a unit");
    for (std::size_t line : l.inputs) check_line(line, text_lines, "input line");
    for (std::size_t line : l.outputs) check_line(line, text_lines, "output line");
  }
}

/// write(g), read back, written again: the same graph and the same text.
inline bool check_round_trip(const FoonGraph& g) {
  std::string written;
  try {
    written = write_foon_string(g);
  } catch (const InputError&) {
    return false;  // a value the text format cannot hold (documented)
  }
  FoonGraph again;
  try {
    again = read_foon_string(written, "written.txt");
  } catch (const ParseError& e) {
    fail("a written graph does not read back", std::string(e.what()) + "\n" + written);
  }
  if (again != g)
    fail("a graph changes when written and read back", written + "\n" + write_foon_string(again));
  if (write_foon_string(again) != written)
    fail("writing a graph twice is not a fixed point", written);
  const FoonGraph merged = merge_universal({g});
  if (merge_universal({g, again}) != merged)
    fail("merging a graph with itself changes its universal FOON", written);
  if (merge_universal({merged}) != merged)
    fail("merging a universal FOON again changes it", written);
  return true;
}

}  // namespace foon_detail

inline FoonCheckReport check_foon_input(std::string_view text) {
  using namespace foon_detail;
  const std::string source = "fuzz.txt";
  const std::size_t lines = line_count(text);
  FoonCheckReport report;

  std::optional<FoonGraph> strict;
  try {
    strict = read_foon_string(text, source);
  } catch (const ParseError& e) {
    check_location(e, source, lines, "read_foon_string");
  }
  report.strict_read = strict.has_value();

  std::optional<FoonGraph> lenient;
  std::vector<ParseError> skipped;
  std::vector<UnitSourceLines> unit_lines;
  try {
    ReadOptions options;
    options.skip_invalid_units = true;
    lenient = read_foon_string(text, source, options, &skipped, &unit_lines);
  } catch (const ParseError& e) {
    check_location(e, source, lines, "lenient read_foon_string");
    if (strict) fail("the lenient reader rejects what the strict one reads", e.what());
  }
  report.lenient_read = lenient.has_value();
  for (const ParseError& e : skipped) check_location(e, source, lines, "skipped unit");
  if (strict && lenient) {
    if (!skipped.empty())
      fail("the lenient reader skips a unit the strict one reads", skipped.front().what());
    if (*strict != *lenient)
      fail("the strict and the lenient reader read different graphs", std::string(text));
  }

  if (lenient) {
    check_unit_lines(*lenient, unit_lines, lines);
    report.written = check_round_trip(*lenient);
    for (const LintFinding& f : lint_foon(*lenient, unit_lines, source, skipped)) {
      if (f.file != source) fail("a lint finding names another file", format_finding(f));
      if (f.line > lines)
        fail("a lint finding names a line after the end of the text", format_finding(f));
      if (f.code.empty() || f.message.empty())
        fail("a lint finding without code or message", format_finding(f));
    }
  }

  try {
    (void)read_object_list_string(text, source);
  } catch (const ParseError& e) {
    check_location(e, source, lines, "read_object_list_string");
  }
  return report;
}

}  // namespace foon::fuzz
