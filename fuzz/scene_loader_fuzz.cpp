// libFuzzer target for the scene YAML loader (foon::sim::load_scene_string)
// and the randomization of what it loads; the checks are in
// scene_fuzz_checks.hpp. A failed check or any exception but the documented
// foon::sim::SceneError ends the run as a crash.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "scene_fuzz_checks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  foon::fuzz::check_scene_input(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
