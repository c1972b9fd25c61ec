// foon::skills tuning files: a SkillTuning read from a YAML file of
// overrides, and the table of every parameter printed for people.
//
// A tuning file is a YAML map from parameter names (skill_tuning_parameters(),
// foon/skills/tuning.hpp) to numbers in the parameter's unit:
//
//   # metres, radians, seconds, as the names say
//   transport_clearance_m: 0.06
//   upright_min_cos: 0.75
//
// Parameters not named keep the value they had (the defaults). An empty file
// changes nothing. Every problem is a TuningFileError naming the file and
// the 1-based line: text that is not YAML, a document that is not a map, a
// key that is no parameter (the message lists none; --print-tuning does), a
// key given twice, a value that is not a number (or not a whole number for
// unit "count"), and a value outside the parameter's inclusive bounds.
// Nothing is applied when there is a problem.
//
// print_tuning() writes one line per parameter, in the table's order, as a
// valid tuning file: "name: current  # unit; default D; bounds [MIN, MAX]; help".
#pragma once

#include <cstddef>
#include <filesystem>
#include <ostream>
#include <string>

#include "foon/error.hpp"
#include "foon/skills/tuning.hpp"

namespace foon::skills {

/// A tuning file that cannot be used. what(): "FILE:LINE: MESSAGE" (LINE
/// 1-based; 0 when the file cannot be read at all).
class TuningFileError : public Error {
 public:
  TuningFileError(std::string file, std::size_t line, std::string message);
  const std::string& file() const { return file_; }
  std::size_t line() const { return line_; }
  /// The message without the "FILE:LINE: " head.
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  std::size_t line_;
  std::string message_;
};

/// `base` with the overrides of the YAML `text` applied; `source_name` names
/// it in errors. Throws TuningFileError.
SkillTuning parse_tuning_yaml(const std::string& text, const std::string& source_name,
                              const SkillTuning& base = {});

/// Reads `file` (parse_tuning_yaml). Throws TuningFileError (line 0) when it
/// cannot be read.
SkillTuning load_tuning_file(const std::filesystem::path& file, const SkillTuning& base = {});

/// Every parameter with its unit, default, `current` value, bounds and help
/// (see above).
void print_tuning(std::ostream& out, const SkillTuning& current = {});

/// `value` as the shortest text that reads back as the same double ("0.05").
std::string tuning_number_text(double value);

}  // namespace foon::skills
