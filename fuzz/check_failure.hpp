// foon::fuzz::CheckFailure: what the checks of a fuzz target (fuzz/*_checks.hpp)
// throw when the library breaks one of its promises on an input. It is no
// foon::Error on purpose: the fuzzers let it escape (a crash and a finding),
// and the regression tests in test/ report it as a failure.
#pragma once

#include <stdexcept>

namespace foon::fuzz {

struct CheckFailure : std::logic_error {
  using std::logic_error::logic_error;
};

}  // namespace foon::fuzz
