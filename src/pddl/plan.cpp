// sas_plan parsing: "(name arg...)" steps, ";" comments, "; cost = N (...)".
#include "foon/pddl/plan.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <string>

#include "foon/error.hpp"

namespace foon::pddl {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

char lower(char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); }

/// "; cost = 5 (unit cost)" -> 5; anything else -> no value. `number_at` is
/// set to the index of the number in `comment`.
std::optional<double> cost_of_comment(std::string_view comment, std::size_t& number_at) {
  std::size_t i = 0;
  auto skip_spaces = [&] {
    while (i < comment.size() && is_space(comment[i])) ++i;
  };
  skip_spaces();
  static constexpr std::string_view kCost = "cost";
  if (comment.size() - i < kCost.size()) return std::nullopt;
  for (std::size_t k = 0; k < kCost.size(); ++k) {
    if (lower(comment[i + k]) != kCost[k]) return std::nullopt;
  }
  i += kCost.size();
  skip_spaces();
  if (i >= comment.size() || comment[i] != '=') return std::nullopt;
  ++i;
  skip_spaces();
  number_at = i;
  const std::string rest(comment.substr(i));
  if (rest.empty()) return std::nullopt;
  char* end = nullptr;
  const double value = std::strtod(rest.c_str(), &end);
  if (end == rest.c_str()) return std::nullopt;
  if (*end != '\0' && !is_space(*end) && *end != '(') return std::nullopt;
  return value;
}

}  // namespace

std::string PlanStep::text() const {
  std::string out = "(" + action;
  for (const std::string& a : args) out += " " + a;
  return out + ")";
}

Plan parse_sas_plan(std::string_view text, const std::string& source_name) {
  Plan plan;
  std::size_t line_no = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(pos, end - pos);
    ++line_no;
    pos = end + 1;

    auto fail = [&](std::size_t index, const std::string& message) -> ParseError {
      return ParseError(source_name, line_no, index + 1, message);
    };

    std::size_t i = 0;
    while (i < line.size() && is_space(line[i])) ++i;
    if (i == line.size()) continue;  // blank
    if (line[i] == ';') {
      std::size_t number_at = 0;
      if (auto cost = cost_of_comment(line.substr(i + 1), number_at)) {
        // strtod also reads "inf", "nan" and overflows to infinity.
        if (!std::isfinite(*cost) || *cost < 0) {
          const std::string_view number = line.substr(i + 1 + number_at);
          std::size_t n = 0;
          while (n < number.size() && static_cast<unsigned char>(number[n]) > ' ' &&
                 static_cast<unsigned char>(number[n]) < 0x7f && number[n] != '(')
            ++n;
          throw fail(i + 1 + number_at, "plan cost '" + std::string(number.substr(0, n)) +
                                            "' is not a finite number >= 0");
        }
        plan.cost = cost;
      }
      continue;
    }
    if (line[i] != '(') {
      throw fail(i, "expected a plan step \"(action arg...)\" or a ';' comment, got '" +
                        std::string(1, line[i]) + "'");
    }
    const std::size_t open = i++;
    PlanStep step;
    bool closed = false;
    while (i < line.size()) {
      const char c = line[i];
      if (is_space(c)) {
        ++i;
        continue;
      }
      if (c == ')') {
        closed = true;
        ++i;
        break;
      }
      if (c == '(') throw fail(i, "unexpected '(' inside a plan step");
      if (c == ';') throw fail(i, "unexpected ';' inside a plan step (missing ')')");
      std::string token;
      while (i < line.size() && !is_space(line[i]) && line[i] != '(' && line[i] != ')' &&
             line[i] != ';') {
        token += lower(line[i]);
        ++i;
      }
      if (step.action.empty()) {
        step.action = std::move(token);
      } else {
        step.args.push_back(std::move(token));
      }
    }
    if (!closed)
      throw fail(line.size(),
                 "missing ')' to close the step opened at column " + std::to_string(open + 1));
    if (step.action.empty()) throw fail(open, "empty plan step \"()\"");
    while (i < line.size() && is_space(line[i])) ++i;
    if (i < line.size() && line[i] == ')') throw fail(i, "unbalanced ')' after the plan step");
    if (i < line.size() && line[i] != ';') {
      throw fail(i, std::string("unexpected text after the plan step: '") + line[i] + "'");
    }
    plan.steps.push_back(std::move(step));
  }
  return plan;
}

}  // namespace foon::pddl
