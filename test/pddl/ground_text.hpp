// Test helper of the pddl tests: a task grounded from PDDL text or files.
#pragma once

#include <filesystem>
#include <string>

#include "foon/pddl/grounder.hpp"
#include "foon/pddl/parser.hpp"

namespace foon::pddl::test {

inline GroundTask ground_text(const std::string& domain_text, const std::string& problem_text) {
  const Domain domain = parse_domain(domain_text, "domain.pddl");
  const Problem problem = parse_problem(problem_text, domain, "problem.pddl");
  return ground(domain, problem);
}

inline GroundTask ground_files(const std::filesystem::path& domain_file,
                               const std::filesystem::path& problem_file) {
  const Domain domain = parse_domain_file(domain_file);
  const Problem problem = parse_problem_file(problem_file, domain);
  return ground(domain, problem);
}

}  // namespace foon::pddl::test
