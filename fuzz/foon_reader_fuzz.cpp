// libFuzzer target for the FOON text reader and what works on its result
// (lenient reading, the writer's round trip, the linter, the object-list
// reader); the checks are in foon_fuzz_checks.hpp. A failed check or any
// exception but the documented foon::ParseError ends the run as a crash.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "foon_fuzz_checks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  foon::fuzz::check_foon_input(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
