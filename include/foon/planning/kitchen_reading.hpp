// KitchenReading: a FOON read as a cook reads it, so that a hand-written file
// whose units, done in the order written, do not follow from one another
// under the literal macro translation (macro_translator.hpp) still plans.
//
// The literal translation is kept whenever the units, done in file order,
// each find their inputs (in_order_run.hpp): such a file is returned
// unchanged, with no rule applied. Otherwise the units are read in file
// order, tracking each physical object as an instance, and three rules,
// each an option, decide what a cook would do where an input is not there:
//
// * second-instance: an input in a state its object no longer has (a bowl
//   needed empty after it was filled, a second egg) is another object of
//   that type: a new instance named "<type>#<k>" (k = 2, 3, ...; "bowl#2",
//   PDDL name bowl_2) that starts in the input's state;
// * ignore-cleanliness: an input that differs from its object's latest
//   state only in cleanliness (clean, dirty, washed, ...) is that object;
//   the cleanliness states are left out of the input (a knife used again
//   without washing it);
// * later-input-as-start: an input that no earlier unit makes but a later
//   one does (an oven that is `off`, turned on first and off last) is a
//   start node: its object is there at the start in that state.
//
// In the cook's reading each object starts when a unit first uses it: the
// start nodes are the nodes materialized that way (not "output of no
// unit"), so the macro problem's :init must be taken from `start_nodes`
// (MacroTranslatorOptions::start_nodes). Relations (`in [bowl]`,
// `contains {carrot}`) name the instance of that type the same unit binds,
// else the type's most recently used instance. Every application of a rule
// is recorded with the unit and input it was applied to, as evidence.
//
// Errors: none beyond those of the graph (an empty graph is returned as is).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "foon/graph/foon_graph.hpp"

namespace foon {

enum class KitchenRule {
  SecondInstance,     ///< "second-instance"
  IgnoreCleanliness,  ///< "ignore-cleanliness"
  LaterInputAsStart,  ///< "later-input-as-start"
};

/// The rule's name as options and reports spell it ("second-instance").
const char* to_string(KitchenRule rule);

struct KitchenRuleOptions {
  bool second_instance = true;
  bool ignore_cleanliness = true;
  bool later_input_as_start = true;
  /// False: the literal translation always (no rule is applied).
  bool enabled() const { return second_instance || ignore_cleanliness || later_input_as_start; }
};

/// One application of a rule: unit `unit` (index into the graph's units),
/// its input `input` (index into FunctionalUnit::inputs) of type `object`.
struct KitchenEvidence {
  KitchenRule rule = KitchenRule::SecondInstance;
  std::size_t unit = 0;
  std::size_t input = 0;
  std::string object;    ///< the FOON type, "bowl"
  std::string instance;  ///< the instance the input was read as, "bowl#2"
  std::string detail;    ///< one sentence: what the object was instead, which unit makes it
};

struct KitchenReading {
  /// The graph to translate: the input graph itself when no rule was needed,
  /// else the same units (same order, same motions) over instance nodes.
  FoonGraph graph;
  /// The nodes of `graph` whose predicates form the macro :init.
  std::vector<NodeIndex> start_nodes;
  std::vector<KitchenEvidence> applied;
  /// True when the literal translation was kept (the units follow in file order).
  bool literal = true;
};

/// Reads `graph` as a cook (see the header comment).
KitchenReading read_as_cook(const FoonGraph& graph, const KitchenRuleOptions& options = {});

/// The FOON type of an instance name: "bowl#2" -> "bowl", "bowl" -> "bowl".
std::string instance_type(const std::string& instance_name);

/// True for the states the ignore-cleanliness rule leaves out (clean, dirty,
/// washed, unwashed, rinsed; case-insensitive).
bool is_cleanliness_state(const std::string& state_name);

}  // namespace foon
