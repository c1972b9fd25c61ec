// foon::sim::SceneError: every problem of a scene at once (messages through foon::printable).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "foon/error.hpp"

namespace foon::sim {

/// One problem found in a scene.
struct SceneProblem {
  std::size_t line = 0;    ///< 1-based line in the scene file; 0 when unknown
  std::size_t column = 0;  ///< 1-based; 0 when unknown
  std::string message;
};

/// All problems of one scene. what() reads
///   FILE:LINE:COLUMN: MESSAGE
///   FILE:LINE:COLUMN: MESSAGE ...
/// one line per problem, sorted by line and column (a location part that is
/// unknown is left out). file(), line(), column() are those of the first
/// problem; message() is all of what() after the first location.
class SceneError : public ParseError {
 public:
  /// `problems` must not be empty.
  SceneError(const std::string& file, std::vector<SceneProblem> problems);
  const std::vector<SceneProblem>& problems() const { return problems_; }

 private:
  SceneError(const std::string& file, std::vector<SceneProblem> sorted, int);
  std::vector<SceneProblem> problems_;
};

}  // namespace foon::sim
