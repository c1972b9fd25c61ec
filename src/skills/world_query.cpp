// Reading the entries of the path-validity check (foon/skills/world_query.hpp).
#include "foon/skills/world_query.hpp"

namespace foon::skills {
namespace {
const std::string kTouches = " touches '";
}  // namespace

std::string contact_object(const std::string& entry) {
  const std::size_t at = entry.rfind(kTouches);
  if (at == std::string::npos || entry.back() != '\'') return "";
  const std::size_t from = at + kTouches.size();
  return entry.substr(from, entry.size() - 1 - from);
}

std::string contact_link(const std::string& entry) {
  const std::size_t at = entry.rfind(kTouches);
  if (at == std::string::npos) return entry;
  return entry.substr(0, at);
}

}  // namespace foon::skills
