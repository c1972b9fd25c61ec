// libFuzzer target for the `sas_plan` reader (foon::pddl::parse_sas_plan) and
// the plan validator on what it reads; the checks are in plan_fuzz_checks.hpp.
// A failed check or any exception but the documented foon::ParseError ends
// the run as a crash.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "plan_fuzz_checks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  foon::fuzz::check_sas_plan_input(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
