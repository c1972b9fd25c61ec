// MacroTranslator: a FOON as a macro-level PDDL domain and problem, as in
// Paulius, Agostini & Lee (RA-L 2023).
//
// * Object-centred predicates (in ?a ?b), (on ?a ?b), (under ?a ?b):
//   object X with state `in [B]` gives (in B X) and (under X B);
//   `contains {a,b}` of X gives (in X a) (under a X) (in X b) (under b X);
//   `empty` of X gives (in X air); `on [B]` of X gives (on B X) (under X B);
//   an object with no `on` relation (and not inside another object) is on the
//   working surface: (on table X) (under X table).
// * Every other state s gives the unary (is-s X), sanitized (`half-peeled` -> is-half-peeled).
// * One parameterless operator per functional unit, named
//   <motion>_<focal object>_<unit index>: preconditions from the inputs, effects
//   the outputs' predicates, deleting the predicates of an input object (matched
//   to the output of the same type) that its output no longer has. An input with
//   no output of its type is unchanged.
// * Every name (object types, relative objects, ingredients, table, air) is a constant.
// * Problem: :init from the start nodes (output of no unit; or the nodes given
//   in the options); :goal from the goal
//   given in the options, else the '!' nodes, else the outputs of the last unit.
//
// Details fixed by the implementation (src/planning/macro_translator.cpp):
// * `in`, `on`, `under` and `contains` are relations only with a relative
//   object or an ingredient set (`[x]` and `{x,y}` are read alike, one relation
//   per name); without one they are unary states like any other (a faucet that
//   is `on` gives (is-on faucet)). `empty` always gives (in X air).
// * Names: sanitize() suffixes PDDL keywords (`and` -> and_obj, `object` ->
//   object_obj), prefixes "o_" to names not starting with a letter (`7up` ->
//   o_7up) and turns a name that sanitizes to nothing into "unnamed". Within one
//   translation, FOON names that are already their own sanitized form keep it;
//   the others, in sorted (byte) order, get the sanitized form or, when another
//   FOON name has it, the first free "<form>_2", "<form>_3", ...; the same for
//   the is-* predicates of state names. node_predicates() uses sanitize() alone.
// * Atoms of preconditions, effects, :init and :goal are sorted and deduplicated;
//   constants are sorted; operators keep the units' order.
// * A goal from the options that several nodes match: the node made by some
//   unit is preferred over a start node, then a '!' node, then the node made by
//   the latest unit, then the lowest node index. When the last unit has no
//   outputs the default goal is the outputs of the last unit that has some.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "foon/graph/foon_graph.hpp"
#include "foon/graph/task_tree.hpp"
#include "foon/pddl/model.hpp"

namespace foon {

struct MacroTranslation {
  pddl::Domain domain;
  pddl::Problem problem;
  /// operator_units[i] is the index of the unit that domain.actions[i] came from.
  std::vector<std::size_t> operator_units;
};

struct MacroTranslatorOptions {
  std::string domain_name = "foon-macro";
  std::string problem_name = "foon-macro-problem";
  /// Goal from the command line: the predicates of the node(s) it matches. Takes
  /// precedence over '!' marks and over the outputs-of-last-unit default.
  std::optional<ObjectGoal> goal;
  /// The nodes whose predicates form :init; none: the start nodes (output of
  /// no unit). The kitchen reading (kitchen_reading.hpp) gives its own.
  std::optional<std::vector<NodeIndex>> start_nodes;
};

class MacroTranslator {
 public:
  explicit MacroTranslator(MacroTranslatorOptions options = {});

  /// Translates. Throws foon::InputError when the graph has no units or when a
  /// given goal matches no object node.
  MacroTranslation translate(const FoonGraph& graph) const;

  /// The predicates that describe one object node (used for :init, :goal and operators).
  static std::vector<pddl::Atom> node_predicates(const ObjectNode& node);

  /// A FOON name as a valid PDDL name: lower case, runs of characters other than
  /// [a-z0-9-] become '_', leading/trailing '_' removed, prefixed when it does not
  /// start with a letter.
  static std::string sanitize(const std::string& name);

 private:
  MacroTranslatorOptions options_;
};

}  // namespace foon
