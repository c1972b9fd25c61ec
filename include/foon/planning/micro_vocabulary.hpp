// foon::micro: the words of the micro domain (pddl/micro_domain.pddl) that
// libfoon's code reads or writes itself: its constants (`hand`, `air`), the
// predicates code builds or looks for (on, under, in, on-table, ...), and the
// PDDL type suffixes of cells and items. Code names them through these
// constants, never as literals, so that a word renamed in the domain is
// renamed here once.
//
// check_micro_vocabulary(): a loaded micro domain must declare every one of
// these words (constants as constants, predicates as predicates with their
// arity); otherwise foon::InputError naming the first missing word. The
// HierarchicalPlanner checks its micro domain with it when it is made.
#pragma once

#include <cstddef>

#include "foon/pddl/model.hpp"

namespace foon::micro {

// Constants (type virtual).
inline constexpr const char* kHand = "hand";  ///< (in hand X): the gripper holds X
inline constexpr const char* kAir = "air";    ///< (on X air), (in X air): nothing on / in X

// Predicates, with their arity.
inline constexpr const char* kOn = "on";        ///< (on A B): B rests on A
inline constexpr const char* kUnder = "under";  ///< (under B A): the inverse of on and in
inline constexpr const char* kIn = "in";        ///< (in C X): X is inside C (or held: C = hand)
inline constexpr const char* kOnTable = "on-table";  ///< (on-table X): X rests on some cell
inline constexpr const char* kClutterFree =
    "clutter-free";                                      ///< (clutter-free B): only food rests on B
inline constexpr const char* kIsUpright = "is-upright";  ///< (is-upright X)
inline constexpr const char* kIsMixed = "is-mixed";      ///< (is-mixed C): C's contents are mixed
inline constexpr const char* kContainer = "container";   ///< static roles, one argument each
inline constexpr const char* kShaker = "shaker";
inline constexpr const char* kBoard = "board";
inline constexpr const char* kCutter = "cutter";
inline constexpr const char* kStirrer = "stirrer";
inline constexpr const char* kFood = "food";

// Types: "<size>-cell", "<size>-item" (size: small, long, wide) and ingredient.
inline constexpr const char* kCellTypeSuffix = "-cell";
inline constexpr const char* kItemTypeSuffix = "-item";
inline constexpr const char* kIngredientType = "ingredient";

/// Throws foon::InputError ("the micro domain 'foon-micro' lacks the predicate
/// (on-table ?x)") when `domain` does not declare one of the words above.
void check_micro_vocabulary(const pddl::Domain& domain);

}  // namespace foon::micro
