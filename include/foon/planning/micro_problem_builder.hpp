// foon::MicroProblemBuilder: the micro-level PDDL problem of one macro step.
//
// For a macro operator A_i (a parameterless action of the MacroTranslator's
// domain) and the atoms perceived now:
// * :objects: the MicroWorld's cells, items and ingredients;
// * :init: the perceived atoms (those whose predicate the micro domain has
//   and whose names are objects or constants; others, e.g. (on floor x), are
//   left out) + the static role facts + the helper facts (on-table,
//   clutter-free) derived from them;
// * :goal: A_i's add effects grounded to instances (micro_goal()),
//   (in hand air): the hand ends empty, and (on C X) for every item X that
//   stands alone on table cell C now and that the grounded effects do not name:
//   what the step only uses (a bottle it pours from, a knife) goes back to
//   where it was, so the layout later steps perceive stays as the scene's
//   (a tall bottle put down next to the glass would block the next pour).
// Grounding of a macro effect atom (names through the InstanceMap):
//   (on table X)  -> (on-table X')            X on some free cell
//   (on B X)      -> (on B' X')
//   (in C I)      -> (in C' I)                I an ingredient
//   (in C X)      -> (in C' X'), or (on C' X') when C' is a board
//   (in C P)      -> (is-mixed C')            P a product (no instance, no ingredient)
//   (p X)         -> (p X')                   when the micro domain has predicate p
//                                             (is-diced, is-sliced, is-upright ...)
//   under atoms (implied by on / in), other states of matter (is-whole,
//   is-cubed: not changed by micro skills) and atoms about air are left out.
// Products: a name the step's add effects use and its preconditions do not,
// that is no scene instance and no ingredient (a salad, a batter, a cocktail:
// any name; the FOON object a unit makes, its type among the unit's outputs
// and not its inputs) is the contents of the container it is in: the C of an
// add effect (in C P) (`in [C]` of the product, or `contains {P}` of C),
// else the one container the add effects name. micro_goal() grounds it as
// (in C P) (so (is-mixed C')) and leaves out the step's other atoms about it
// ((on table P) of a product that states no container, its states such as
// is-mixed); a product in no container is a foon::InputError naming it.
// Throws foon::InputError when a name cannot be resolved (InstanceMap).
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "foon/pddl/model.hpp"
#include "foon/perceiver.hpp"
#include "foon/planning/instance_map.hpp"

namespace foon {

class MicroProblemBuilder {
 public:
  /// Copies the domain and the map.
  MicroProblemBuilder(pddl::Domain micro_domain, InstanceMap instances);

  /// The grounded goal atoms of a macro step (without (in hand air)), sorted,
  /// unique. Throws foon::InputError for a product in no container.
  std::vector<pddl::Atom> micro_goal(const pddl::Action& macro_step) const;
  /// The products the macro step makes (see above): sorted.
  std::set<std::string> products(const pddl::Action& macro_step) const;
  /// The macro object (a container) a product of the step is in: C of an add
  /// effect (in C P), else the one container the add effects name; nullopt
  /// when there is none or there are several.
  std::optional<std::string> product_container(const pddl::Action& macro_step,
                                               const std::string& product) const;
  /// The macro step's positive precondition atoms (those of its conjunction)
  /// grounded by the same rules, sorted, unique: what perception should show
  /// before the step (used by repair to tell which no longer hold).
  std::vector<pddl::Atom> grounded_preconditions(const pddl::Action& macro_step) const;
  /// One macro atom in micro terms (see the rules above); empty when it has
  /// none. Throws foon::InputError when a name cannot be resolved.
  std::vector<pddl::Atom> ground(const pddl::Atom& macro_atom) const;
  /// The micro problem of a macro step in the perceived state. `layout`: the
  /// state the put-back goals are taken from (default: `perceived`); a repair
  /// passes the state perceived when the step began; an item is then put
  /// back only where no other item stands now, and not when it lies on
  /// another cell now (knocked there: it is left where it lies).
  /// `extra_goals`: more goal atoms (a repair moving an object out of the
  /// arm's way: (on cell_1_0 bottle_vodka)); the items they name get no
  /// put-back goal.
  pddl::Problem build(const pddl::Action& macro_step, const PredicateSet& perceived,
                      const std::string& problem_name = "micro-step",
                      const PredicateSet* layout = nullptr,
                      const std::vector<pddl::Atom>& extra_goals = {}) const;

  const pddl::Domain& domain() const { return domain_; }
  const InstanceMap& instances() const { return instances_; }

 private:
  pddl::Domain domain_;
  InstanceMap instances_;
};

}  // namespace foon
