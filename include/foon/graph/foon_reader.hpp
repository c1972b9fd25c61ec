// Reader for the FOON text format, as the public FOON dataset writes it.
//
//   O<id>\t<type>\t<0|1>[\t!|\t<annotation>]      object node (0|1: motion identifier)
//   S<id>\t<state>[\t[relative]|\t{a,b,...}]      state of the preceding object
//   M<id>\t<motion>[\t<time>...]                   motion node; inputs before it, outputs after
//   //                                             end of a functional unit
//   # ...                                          comment (`# Source:` lines are kept)
//
// CRLF, trailing tabs and spaces, blank lines, a leading `//` and a final unit
// without `//` are tolerated; fields are trimmed, ingredient names too, and empty
// ones are ignored (`{salt,}` is `{salt}`). A unit needs exactly one M line, at
// least one input and at least one output object (see ReadOptions).
// Errors: foon::ParseError "FILE:LINE:COLUMN: expected ... but found ...";
// foon::IoError when the file cannot be read.
// Lenient reading (lenient_read_options(), `foon info`, `merge`, `lint`): every
// irregularity the strict reader rejects inside a FOON line is read normalized
// (`00` as `0`) or leaves its one unit out, each with a warning naming
// FILE:LINE:COLUMN and what was expected (ReadReport). Only a line that is no
// FOON line (another first letter, binary data) and an 'S' line without an 'O'
// line before it in its unit throw in both modes.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "foon/error.hpp"

#include "foon/graph/foon_graph.hpp"

namespace foon {

/// Parses FOON text. `source_name` is used in error messages (e.g. the file name).
FoonGraph read_foon_string(std::string_view text, const std::string& source_name = "<string>");

/// Reads a FOON file; error messages name the file.
FoonGraph read_foon_file(const std::filesystem::path& path);

/// How the reader treats functional units that are malformed as a whole, and
/// lines the strict reader rejects.
struct ReadOptions {
  /// false (the default of the overloads above): throw foon::ParseError.
  /// true: leave such a unit out and go on after its `//`. This covers a unit
  /// without an 'M' line, with two 'M' lines, or without input or output objects
  /// (the public dataset has one unit without 'M' and one without outputs).
  /// Errors in the syntax of a line still throw (unless normalize_lines).
  bool skip_invalid_units = false;
  /// true: a line the strict reader rejects is read normalized when what it
  /// means is clear (a motion identifier `00` or `01`, `1!`, a missing motion
  /// identifier read as `0`, an empty column before it, blanks before the line
  /// letter or after an id, a UTF-8 byte order mark inside the file, a second
  /// annotation or extra `S` column ignored, an unclosed `{`/`[` closed at the
  /// end of its column, text after `}`/`]` or `//` ignored, `/` read as `//`),
  /// each with a warning in ReadReport::normalized. Any other error in an
  /// O/S/M line is a unit malformed as a whole (see skip_invalid_units).
  /// Not covered: a line starting with another character, an 'S' line without
  /// its 'O' line; they throw.
  bool normalize_lines = false;
};

/// The reading of `foon info`, `merge` and `lint`: both options on.
ReadOptions lenient_read_options();

/// Where one functional unit of the graph is written (1-based line numbers), for
/// tools that point at the text, such as the linter.
struct UnitSourceLines {
  std::size_t first = 0;             ///< the unit's first line (its first 'O' line)
  std::size_t motion = 0;            ///< its 'M' line
  std::vector<std::size_t> inputs;   ///< 'O' line of each entry of FunctionalUnit::inputs
  std::vector<std::size_t> outputs;  ///< 'O' line of each entry of FunctionalUnit::outputs
};

/// As above; each unit left out is appended to `skipped` (if given) as the
/// ParseError the strict reader would have thrown (lines read normalized are
/// not reported here: use the ReadReport overload). `lines` (if given) is
/// appended one entry per unit of the returned graph, in the same order.
FoonGraph read_foon_string(std::string_view text, const std::string& source_name,
                           const ReadOptions& options, std::vector<ParseError>* skipped = nullptr,
                           std::vector<UnitSourceLines>* lines = nullptr);
FoonGraph read_foon_file(const std::filesystem::path& path, const ReadOptions& options,
                         std::vector<ParseError>* skipped = nullptr,
                         std::vector<UnitSourceLines>* lines = nullptr);

/// What a lenient reading reports. Each ParseError is what the strict reader
/// throws there; a normalized line's message ends in what was read instead
/// ("...; read as '0'").
struct ReadReport {
  std::vector<ParseError> units_left_out;   ///< one per unit left out
  std::vector<ParseError> normalized;       ///< one per irregularity read normalized
  std::vector<UnitSourceLines> unit_lines;  ///< one per unit of the graph
};

FoonGraph read_foon_string(std::string_view text, const std::string& source_name,
                           const ReadOptions& options, ReadReport& report);
FoonGraph read_foon_file(const std::filesystem::path& path, const ReadOptions& options,
                         ReadReport& report);

/// Reads a list of objects (O and S lines; `//` separators optional) such as a
/// kitchen file for task-tree retrieval.
std::vector<ObjectNode> read_object_list_file(const std::filesystem::path& path);
std::vector<ObjectNode> read_object_list_string(std::string_view text,
                                                const std::string& source_name = "<string>");

}  // namespace foon
