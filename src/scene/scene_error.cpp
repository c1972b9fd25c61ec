// SceneError: one message listing every problem of a scene.
#include "foon/scene/scene_error.hpp"

#include <algorithm>
#include <utility>

#include "foon/printable.hpp"

namespace foon::sim {
namespace {

/// Sorted, each message through foon::printable (they quote names and values
/// as written, which may hold control characters).
std::vector<SceneProblem> sorted(std::vector<SceneProblem> problems) {
  for (SceneProblem& p : problems) p.message = printable(p.message);
  std::stable_sort(problems.begin(), problems.end(),
                   [](const SceneProblem& a, const SceneProblem& b) {
                     // Problems with no line go last.
                     const std::size_t la = a.line == 0 ? SIZE_MAX : a.line;
                     const std::size_t lb = b.line == 0 ? SIZE_MAX : b.line;
                     return la != lb ? la < lb : a.column < b.column;
                   });
  if (problems.empty()) problems.push_back({0, 0, "invalid scene"});
  return problems;
}

/// The message after the first problem's location prefix.
std::string tail(const std::string& file, const std::vector<SceneProblem>& problems) {
  std::string text = problems.front().message;
  for (std::size_t i = 1; i < problems.size(); ++i)
    text +=
        "\n" + ParseError::format(file, problems[i].line, problems[i].column, problems[i].message);
  return text;
}

}  // namespace

SceneError::SceneError(const std::string& file, std::vector<SceneProblem> problems)
    : SceneError(file, sorted(std::move(problems)), 0) {}

SceneError::SceneError(const std::string& file, std::vector<SceneProblem> s, int)
    : ParseError(file, s.front().line, s.front().column, tail(file, s)), problems_(std::move(s)) {}

}  // namespace foon::sim
