// foon::SizeClass: the size class of table cells and of the items on them.
// An item goes only onto a cell of its class. small: cups, bottles, shakers;
// long: knives, spoons, a celery stick; wide: cutting boards, mixing bowls.
//
// One enum for the micro domain (its <size>-cell / <size>-item types, see
// foon/planning/micro_world.hpp) and for scenes (foon::sim::SizeCategory is
// this type), so that no code converts between two.
#pragma once

#include <optional>
#include <string>

namespace foon {

enum class SizeClass { Small, Long, Wide };

/// "small", "long", "wide".
const char* to_string(SizeClass size);
/// The inverse of to_string(SizeClass); std::nullopt for any other text.
std::optional<SizeClass> size_class_from_string(const std::string& text);

}  // namespace foon
