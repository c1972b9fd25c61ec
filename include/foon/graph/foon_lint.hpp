// Linter for FOON files: problems that the reader accepts but that a planner,
// or the person who annotated the recipe, should know about (`foon lint`).
//
// Checks, by code (severity):
//   malformed-unit        (warning) a unit malformed as a whole (no 'M' line, no
//                         inputs or outputs); the lenient reader, and so `foon plan`,
//                         leaves it out
//   no-units              (error)   no functional unit is left: nothing to plan
//   input-made-later      (warning) an input that no earlier unit makes but a later
//                         one does, so it is no start node either
//   input-not-produced    (warning) an input that matches no earlier output although
//                         earlier units made that object type in other states: its
//                         states do not carry over from the unit that made it
//   input-not-latest-state (warning) an input that matches an earlier output, but
//                         the latest unit that made its type left it in other
//                         states, and no other object of the type in these states
//                         is left (made and not consumed since, or a start node)
//   irregular-line        (warning) a line the strict reader rejects, read
//                         normalized (ReadReport::normalized; FILE:LINE:COLUMN)
//   unit-changes-nothing  (warning) a unit whose outputs are exactly its inputs
//   duplicate-object-id   (warning) one object id ('O' digits) naming two object types
//   goal-not-produced     (warning) an object marked '!' that no unit makes
//   no-goal-marker        (warning) no object is marked '!' (the planner then takes
//                         the outputs of the last unit as the goal)
//   syntax-error          (error)   the reader's ParseError, see lint_finding_from()
//
// Objects are compared the way the macro translator sees them: type, states,
// relative objects and ingredients; ids and the motion identifier do not count.
// Only what makes a file unusable for planning is an error; everything the
// public dataset commonly contains is a warning.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "foon/error.hpp"
#include "foon/graph/foon_graph.hpp"
#include "foon/graph/foon_reader.hpp"

namespace foon {

enum class LintSeverity { Warning, Error };

/// "warning" or "error".
const char* to_string(LintSeverity severity);

/// One problem found in a FOON file.
struct LintFinding {
  LintSeverity severity = LintSeverity::Warning;
  std::string file;
  std::size_t line = 0;    ///< 1-based; 0 when unknown
  std::size_t column = 0;  ///< 1-based; 0 when unknown (only syntax errors have one)
  std::string code;        ///< short kebab-case id, e.g. "input-not-produced"
  std::string message;
};

/// "FILE:LINE: warning: MESSAGE [code]" (":COLUMN" after LINE when known).
/// MESSAGE is foon::printable(message): no control character is printed raw.
std::string format_finding(const LintFinding& finding);

/// Checks a graph read from `file`. `lines` gives where each unit is written
/// (as read_foon_string fills it; entries missing or short give line 0) and
/// `skipped` the units the lenient reader left out, `normalized` the lines it read
/// normalized (ReadReport). Findings are sorted by line.
std::vector<LintFinding> lint_foon(const FoonGraph& graph,
                                   const std::vector<UnitSourceLines>& lines,
                                   const std::string& file,
                                   const std::vector<ParseError>& skipped = {},
                                   const std::vector<ParseError>& normalized = {});

/// Reads FOON text leniently (lenient_read_options()) and lints it. Throws
/// foon::ParseError when a line is no FOON line (see foon_reader.hpp).
std::vector<LintFinding> lint_foon_string(std::string_view text, const std::string& source_name);

/// As above for a file; also throws foon::IoError when it cannot be read.
std::vector<LintFinding> lint_foon_file(const std::filesystem::path& path);

/// The reader's error as an error finding with code "syntax-error".
/// Every finding's message, here and from lint_foon(), quotes the input's text
/// through foon::printable() (a type holding '\r' shows as \r).
LintFinding lint_finding_from(const ParseError& error);

}  // namespace foon
