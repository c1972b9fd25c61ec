// The grounder in four stages:
//
// 1. World: objects (constants, then problem objects) and types as integer
//    ids, predicates with their arity, fluent = appears in some effect.
// 2. Variants: each precondition (and the goal) in negation normal form,
//    quantifiers resolved (exists -> extra variables, not-exists -> a
//    conjunction over the objects), then in disjunctive normal form; each
//    disjunct is a Variant: typed variables (the schema's parameters first),
//    positive atoms to join, negative and equality constraints, effects.
// 3. Relaxed exploration, semi-naive: in layer k, a variant with positive
//    atoms A1..An is instantiated once for each i with Ai matched against the
//    atoms new in layer k-1, Aj (j<i) against older atoms and Aj (j>i) against
//    all atoms so far, so that every binding is found exactly once. A join
//    matches one atom at a time (the new-atom one first, then the one with the
//    most bound arguments), drawing candidates from a per-argument index.
// 4. Task: ground actions over fluent atoms, then, until nothing changes,
//    atoms never deleted are constant-true and atoms never added (and false
//    initially) unreachable, and actions that need them otherwise, or that
//    cannot change the state, are dropped.
#include "foon/pddl/grounder.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "foon/error.hpp"
#include "foon/pddl/parser.hpp"

namespace foon::pddl {
namespace {

using Clock = std::chrono::steady_clock;

// ---- stage 1: the world ---------------------------------------------------------

struct World {
  std::vector<std::string> object_names;
  std::unordered_map<std::string, int> object_id;
  std::vector<std::string> type_names;           ///< 0 is the root `object`
  std::unordered_map<std::string, int> type_id;  ///< "" and "object" -> 0
  /// The type tree in depth-first order: type u is t or below it exactly when
  /// type_first[t] <= type_first[u] < type_end[t].
  std::vector<std::size_t> type_first, type_end;
  std::vector<std::size_t> object_type_first;  ///< type_first of each object's declared type
  /// Object ids ordered by type_first of their type (then id): the objects of
  /// type t and its subtypes are typed_objects[type_objects_begin[t] ..
  /// type_objects_end[t]).
  std::vector<int> typed_objects;
  std::vector<std::size_t> type_objects_begin, type_objects_end;
  std::vector<std::string> pred_names;
  std::vector<std::size_t> pred_arity;
  std::unordered_map<std::string, int> pred_id;
  std::vector<char> fluent;

  std::size_t objects() const { return object_names.size(); }
  /// Whether an object is of type t or of one of its subtypes.
  bool is_of_type(int object, int type) const {
    const std::size_t at = object_type_first[static_cast<std::size_t>(object)];
    return type_first[static_cast<std::size_t>(type)] <= at &&
           at < type_end[static_cast<std::size_t>(type)];
  }
  /// The objects of type t and of its subtypes.
  const int* type_objects(int type) const {
    return typed_objects.data() + type_objects_begin[static_cast<std::size_t>(type)];
  }
  std::size_t type_object_count(int type) const {
    return type_objects_end[static_cast<std::size_t>(type)] -
           type_objects_begin[static_cast<std::size_t>(type)];
  }
};

World make_world(const Domain& domain, const Problem& problem) {
  World w;
  w.type_names.push_back("object");
  w.type_id[""] = 0;
  w.type_id["object"] = 0;
  std::vector<std::string> parent_name(1);
  for (const TypedName& t : domain.types) {
    if (t.name.empty() || t.name == "object") continue;
    if (w.type_id.count(t.name))
      throw InputError("domain :types: type '" + t.name + "' is declared twice");
    w.type_id[t.name] = static_cast<int>(w.type_names.size());
    w.type_names.push_back(t.name);
    parent_name.push_back(t.type);
  }
  const std::size_t types = w.type_names.size();
  std::vector<std::vector<std::size_t>> children(types);
  for (std::size_t i = 1; i < types; ++i) {
    const auto it = w.type_id.find(parent_name[i]);
    if (it == w.type_id.end()) {
      throw InputError("domain :types: type '" + w.type_names[i] +
                       "' has the undefined parent type '" + parent_name[i] + "'");
    }
    children[static_cast<std::size_t>(it->second)].push_back(i);
  }
  // Depth-first numbering from the root, with an explicit stack (a chain of
  // types is as deep as it is long); a type not reached has a cycle above it.
  constexpr std::size_t kNotReached = SIZE_MAX;
  w.type_first.assign(types, kNotReached);
  w.type_end.assign(types, kNotReached);
  {
    std::vector<std::pair<std::size_t, std::size_t>> stack{{0, 0}};  // (type, next child)
    std::size_t counter = 0;
    w.type_first[0] = counter++;
    while (!stack.empty()) {
      auto& [t, next] = stack.back();
      if (next < children[t].size()) {
        const std::size_t c = children[t][next++];
        w.type_first[c] = counter++;
        stack.emplace_back(c, 0);
      } else {
        w.type_end[t] = counter;
        stack.pop_back();
      }
    }
  }
  for (std::size_t i = 1; i < types; ++i) {
    if (w.type_first[i] == kNotReached) {
      throw InputError("domain :types: type '" + w.type_names[i] + "' is its own ancestor (cycle)");
    }
  }
  auto add_object = [&](const TypedName& o, const char* where) {
    if (o.name.empty() || o.name[0] == '?') {
      throw InputError(std::string(where) + ": '" + o.name + "' is not an object name");
    }
    const auto ti = w.type_id.find(o.type);
    if (ti == w.type_id.end()) {
      throw InputError(std::string(where) + ": object '" + o.name + "' has the undefined type '" +
                       o.type + "'");
    }
    if (w.object_id.count(o.name)) {
      throw InputError(std::string(where) + ": object '" + o.name + "' is declared twice");
    }
    const int id = static_cast<int>(w.object_names.size());
    w.object_id[o.name] = id;
    w.object_names.push_back(o.name);
    w.object_type_first.push_back(w.type_first[static_cast<std::size_t>(ti->second)]);
  };
  for (const TypedName& c : domain.constants) add_object(c, "domain :constants");
  for (const TypedName& o : problem.objects) add_object(o, "problem :objects");
  w.typed_objects.resize(w.objects());
  for (std::size_t o = 0; o < w.objects(); ++o) w.typed_objects[o] = static_cast<int>(o);
  std::stable_sort(w.typed_objects.begin(), w.typed_objects.end(), [&](int a, int b) {
    return w.object_type_first[static_cast<std::size_t>(a)] <
           w.object_type_first[static_cast<std::size_t>(b)];
  });
  std::vector<std::size_t> keys(w.objects());
  for (std::size_t i = 0; i < keys.size(); ++i) {
    keys[i] = w.object_type_first[static_cast<std::size_t>(w.typed_objects[i])];
  }
  w.type_objects_begin.resize(types);
  w.type_objects_end.resize(types);
  for (std::size_t t = 0; t < types; ++t) {
    w.type_objects_begin[t] = static_cast<std::size_t>(
        std::lower_bound(keys.begin(), keys.end(), w.type_first[t]) - keys.begin());
    w.type_objects_end[t] = static_cast<std::size_t>(
        std::lower_bound(keys.begin(), keys.end(), w.type_end[t]) - keys.begin());
  }
  for (const PredicateSchema& p : domain.predicates) {
    if (w.pred_id.count(p.name))
      throw InputError("domain :predicates: predicate '" + p.name + "' is declared twice");
    w.pred_id[p.name] = static_cast<int>(w.pred_names.size());
    w.pred_names.push_back(p.name);
    w.pred_arity.push_back(p.parameters.size());
  }
  w.fluent.assign(w.pred_names.size(), 0);
  for (const Action& a : domain.actions) {
    for (const auto* list : {&a.add, &a.del}) {
      for (const Atom& atom : *list) {
        const auto it = w.pred_id.find(atom.predicate);
        if (it == w.pred_id.end()) {
          throw InputError("action '" + a.name + "': effect uses the undefined predicate '" +
                           atom.predicate + "'");
        }
        w.fluent[static_cast<std::size_t>(it->second)] = 1;
      }
    }
  }
  return w;
}

// ---- stage 2: conditions as variants -----------------------------------------

struct Term {
  bool var = false;
  int id = 0;  ///< variable index or object id
  bool operator==(const Term& o) const { return var == o.var && id == o.id; }
  bool operator<(const Term& o) const { return var != o.var ? var < o.var : id < o.id; }
};

struct Lit {
  bool equality = false;
  bool positive = true;
  int pred = -1;
  std::vector<Term> args;
  bool operator==(const Lit& o) const {
    return equality == o.equality && positive == o.positive && pred == o.pred && args == o.args;
  }
  bool operator<(const Lit& o) const {
    if (equality != o.equality) return equality < o.equality;
    if (pred != o.pred) return pred < o.pred;
    if (args != o.args) return args < o.args;
    return positive < o.positive;
  }
};

struct Formula {
  enum class Kind { True, False, Lit, And, Or };
  Kind kind = Kind::True;
  Lit lit;
  std::vector<Formula> children;
};

using Clause = std::vector<Lit>;

constexpr std::size_t kMaxExpandedLiterals = 1'000'000;

class ConditionCompiler {
 public:
  ConditionCompiler(const World& w, std::vector<int>& var_types, std::string where,
                    std::size_t max_disjuncts)
      : w_(w), var_types_(var_types), where_(std::move(where)), max_disjuncts_(max_disjuncts) {}

  void bind(const std::string& name, Term t) { scope_.emplace_back(name, t); }

  /// The condition in negation normal form (negated when !positive). The
  /// recursion follows the nesting of `c`, at most kMaxNesting levels (the
  /// parser's limit; a model built in code is held to it here).
  Formula compile(const Condition& c, bool positive) {
    if (depth_ >= kMaxNesting) {
      fail_limit("the condition is nested deeper than " + std::to_string(kMaxNesting) +
                 " levels (pddl::kMaxNesting)");
    }
    ++depth_;
    Formula f = compile_level(c, positive);
    --depth_;
    return f;
  }

  Formula compile_level(const Condition& c, bool positive) {
    using K = Condition::Kind;
    Formula f;
    switch (c.kind) {
      case K::True:
        f.kind = positive ? Formula::Kind::True : Formula::Kind::False;
        return f;
      case K::Atom:
      case K::Equals: {
        f.kind = Formula::Kind::Lit;
        f.lit.positive = positive;
        if (++literals_ > kMaxExpandedLiterals) too_large();
        if (c.kind == K::Equals) {
          if (c.atom.args.size() != 2) fail("'=' needs exactly two terms");
          f.lit.equality = true;
        } else {
          const auto it = w_.pred_id.find(c.atom.predicate);
          if (it == w_.pred_id.end()) fail("undefined predicate '" + c.atom.predicate + "'");
          f.lit.pred = it->second;
          if (w_.pred_arity[static_cast<std::size_t>(it->second)] != c.atom.args.size()) {
            fail("predicate '" + c.atom.predicate + "' takes " +
                 std::to_string(w_.pred_arity[static_cast<std::size_t>(it->second)]) +
                 " arguments, got " + std::to_string(c.atom.args.size()));
          }
        }
        for (const std::string& a : c.atom.args) f.lit.args.push_back(term(a));
        return f;
      }
      case K::Not:
        if (c.children.size() != 1) fail("'not' needs exactly one condition");
        return compile(c.children.front(), !positive);
      case K::And:
      case K::Or: {
        f.kind = (c.kind == K::And) == positive ? Formula::Kind::And : Formula::Kind::Or;
        for (const Condition& child : c.children) f.children.push_back(compile(child, positive));
        return f;
      }
      case K::Exists: {
        if (c.children.size() != 1) fail("'exists' needs exactly one condition");
        std::vector<int> types;
        for (const TypedName& v : c.variables) {
          if (v.name.size() < 2 || v.name[0] != '?') fail("'" + v.name + "' is not a variable");
          const auto ti = w_.type_id.find(v.type);
          if (ti == w_.type_id.end())
            fail("variable " + v.name + " has the undefined type '" + v.type + "'");
          types.push_back(ti->second);
        }
        if (positive) {
          // Existential variables become variables of the disjuncts; one with
          // no object to take makes the whole exists false.
          for (int t : types) {
            if (w_.type_object_count(t) == 0) {
              f.kind = Formula::Kind::False;
              return f;
            }
          }
          const std::size_t mark = scope_.size();
          for (std::size_t i = 0; i < c.variables.size(); ++i) {
            bind(c.variables[i].name, Term{true, static_cast<int>(var_types_.size())});
            var_types_.push_back(types[i]);
          }
          f = compile(c.children.front(), true);
          scope_.resize(mark);
          return f;
        }
        // not exists = for all objects: not child
        f.kind = Formula::Kind::And;
        expand_forall(c, types, f);
        return f;
      }
    }
    fail("unknown condition kind");
  }

  /// The disjunctive normal form, each disjunct simplified; none = false.
  std::vector<Clause> dnf(const Formula& f) {
    switch (f.kind) {
      case Formula::Kind::True:
        return {Clause{}};
      case Formula::Kind::False:
        return {};
      case Formula::Kind::Lit:
        return {Clause{f.lit}};
      case Formula::Kind::Or: {
        std::vector<Clause> out;
        for (const Formula& child : f.children) {
          for (Clause& c : dnf(child)) {
            out.push_back(std::move(c));
            if (out.size() > max_disjuncts_) too_many_disjuncts();
          }
        }
        return out;
      }
      case Formula::Kind::And: {
        if (std::all_of(f.children.begin(), f.children.end(),
                        [](const Formula& c) { return c.kind == Formula::Kind::Lit; })) {
          Clause c;
          c.reserve(f.children.size());
          for (const Formula& child : f.children) c.push_back(child.lit);
          return {std::move(c)};
        }
        std::vector<Clause> out{Clause{}};
        for (const Formula& child : f.children) {
          std::vector<Clause> part = dnf(child);
          if (part.empty()) return {};
          if (part.size() == 1) {
            for (Clause& c : out) c.insert(c.end(), part.front().begin(), part.front().end());
            continue;
          }
          if (out.size() * part.size() > max_disjuncts_) too_many_disjuncts();
          std::vector<Clause> next;
          next.reserve(out.size() * part.size());
          for (const Clause& a : out) {
            for (const Clause& b : part) {
              Clause c = a;
              c.insert(c.end(), b.begin(), b.end());
              next.push_back(std::move(c));
            }
          }
          out = std::move(next);
        }
        return out;
      }
    }
    return {};
  }

  [[noreturn]] void fail(const std::string& what) const { throw InputError(where_ + ": " + what); }
  [[noreturn]] void fail_limit(const std::string& what) const {
    throw GroundingLimitExceeded(where_ + ": " + what);
  }

 private:
  Term term(const std::string& name) {
    if (!name.empty() && name[0] == '?') {
      for (auto it = scope_.rbegin(); it != scope_.rend(); ++it) {
        if (it->first == name) return it->second;
      }
      fail("unbound variable " + name);
    }
    const auto it = w_.object_id.find(name);
    if (it == w_.object_id.end()) {
      fail("undefined constant '" + name +
           "' (not an object of the problem nor a constant of the domain)");
    }
    return Term{false, it->second};
  }

  /// One conjunct per combination of objects for the variables (the last
  /// variable varies fastest), enumerated like an odometer: any number of
  /// variables without recursion.
  void expand_forall(const Condition& c, const std::vector<int>& types, Formula& out) {
    const std::size_t n = types.size();
    for (int t : types) {
      if (w_.type_object_count(t) == 0) return;  // no combination: an empty conjunction
    }
    const std::size_t mark = scope_.size();
    std::vector<std::size_t> at(n, 0);
    for (std::size_t i = 0; i < n; ++i)
      bind(c.variables[i].name, Term{false, w_.type_objects(types[i])[0]});
    for (;;) {
      out.children.push_back(compile(c.children.front(), false));
      std::size_t i = n;
      for (;;) {
        if (i == 0) {
          scope_.resize(mark);
          return;
        }
        --i;
        const bool carry = ++at[i] == w_.type_object_count(types[i]);
        if (carry) at[i] = 0;
        scope_[mark + i].second = Term{false, w_.type_objects(types[i])[at[i]]};
        if (!carry) break;
      }
    }
  }

  [[noreturn]] void too_many_disjuncts() const {
    fail_limit("the condition has more than " + std::to_string(max_disjuncts_) +
               " disjuncts in disjunctive normal form (GrounderOptions::max_disjuncts)");
  }
  [[noreturn]] void too_large() const {
    fail_limit("the condition expands to more than " + std::to_string(kMaxExpandedLiterals) +
               " literals ('not exists' is expanded over the objects)");
  }

  const World& w_;
  std::vector<int>& var_types_;
  std::string where_;
  std::size_t max_disjuncts_;
  std::vector<std::pair<std::string, Term>> scope_;
  std::size_t literals_ = 0;
  std::size_t depth_ = 0;
};

struct AtomTemplate {
  int pred = -1;
  std::vector<Term> args;
};

/// A check during the join, done as soon as all its variables are bound.
struct Constraint {
  enum class Kind { Equal, Different, StaticAbsent };
  Kind kind = Kind::Equal;
  Term a, b;          ///< Equal, Different
  AtomTemplate atom;  ///< StaticAbsent
};

struct JoinStep {
  std::size_t atom = 0;  ///< index into Variant::join
  int range = 0;         ///< 0: old atoms, 1: new atoms, 2: all atoms
  std::vector<std::size_t> checks;
};

struct JoinPlan {
  std::vector<std::size_t> initial_checks;
  std::vector<JoinStep> steps;
  std::vector<int> free_vars;                         ///< bound by enumeration, in order
  std::vector<std::vector<std::size_t>> free_checks;  ///< after each free variable
};

struct Variant {
  int schema = -1;  ///< index into domain.actions; -1 for the goal
  std::size_t params = 0;
  std::vector<int> var_types;
  std::vector<int> prebound;  ///< object id or -1, from (= ?x c)
  std::vector<AtomTemplate> join;
  std::vector<char> join_fluent;
  std::vector<AtomTemplate> negative;  ///< fluent atoms that must be false
  std::vector<Constraint> constraints;
  std::vector<AtomTemplate> add, del;
  /// No variable in the join atoms: instantiated once, when all of them are reachable.
  bool ground_join = false;
  /// One per join atom (as the new-atom one); one (all atoms) if none or ground_join.
  std::vector<JoinPlan> plans;
};

// ---- fact store -------------------------------------------------------------

struct VecHash {
  std::size_t operator()(const std::vector<int>& v) const {
    std::size_t h = 1469598103934665603ull;
    for (int x : v) h = (h ^ static_cast<std::size_t>(static_cast<unsigned>(x))) * 1099511628211ull;
    return h;
  }
};

struct PredFacts {
  std::size_t arity = 0;
  std::size_t count = 0;
  std::vector<int> args;                                             ///< flat, arity per fact
  std::unordered_map<std::vector<int>, std::uint32_t, VecHash> ids;  ///< committed and pending
  /// [position]: object -> ids of the committed facts with it there, ascending
  /// (sparse: memory in proportion to the facts, not to predicates x objects).
  std::vector<std::unordered_map<int, std::vector<std::uint32_t>>> index;
  std::vector<int> pending;  ///< flat, not yet committed
  std::size_t old_end = 0, cur_end = 0;
  /// Ground-join variants waiting for a fact not committed yet (see explore()).
  std::unordered_map<std::vector<int>, std::vector<std::uint32_t>, VecHash> waiting;

  /// The committed facts with `object` at `position` (none: nullptr).
  const std::vector<std::uint32_t>* with(std::size_t position, int object) const {
    const auto& at = index[position];
    const auto it = at.find(object);
    return it == at.end() ? nullptr : &it->second;
  }

  const int* fact(std::size_t i) const { return args.data() + i * arity; }
  bool contains(const std::vector<int>& key) const { return ids.count(key) > 0; }
  std::size_t pending_count() const {
    return arity == 0 ? (ids.size() - count) : pending.size() / arity;
  }
};

struct ActionDraft {
  int schema;
  std::vector<int> args;                          ///< object ids of the parameters
  std::vector<std::uint32_t> pre, neg, add, del;  ///< global fact ids
  bool dropped = false;
};

/// What build_task() works on, phase by phase: global fact ids (per
/// predicate offsets, the goal atom's id), the drafted actions, which facts
/// hold initially, are constant or unreachable, and their task ids.
struct TaskBuild {
  std::vector<std::size_t> offset;
  bool goal_actions = false;
  std::uint32_t goal_fact = 0;
  std::size_t total = 0;
  std::vector<ActionDraft> drafts;
  std::vector<char> init, constant, unreachable;
  std::vector<std::uint32_t> id_of;
  std::optional<AtomId> goal_atom;
};

constexpr std::uint32_t kNoFact = UINT32_MAX;

void sort_unique(std::vector<std::uint32_t>& v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
}

class Grounder {
 public:
  Grounder(const Domain& d, const Problem& p, const GrounderOptions& o)
      : domain_(d), problem_(p), options_(o), start_(Clock::now()), w_(make_world(d, p)) {}

  GroundTask run();

 private:
  void load_init();
  void build_variants();
  void add_variants(int schema, const Condition& condition, const std::vector<TypedName>& params,
                    const std::string& where, std::vector<Variant>& out);
  bool make_variant(Variant& v, const Clause& clause, const std::vector<int>& all_var_types);
  void plan_joins(Variant& v) const;
  void explore();
  void run_plan(std::size_t variant_index, const Variant& v, const JoinPlan& plan);
  void join(const Variant& v, const JoinPlan& plan);
  void open_step(const Variant& v, const JoinPlan& plan, std::size_t step);
  bool bind_fact(const Variant& v, const AtomTemplate& atom, const PredFacts& f, std::size_t id);
  void unbind_fresh(std::size_t from);
  void enumerate_free(const Variant& v, const JoinPlan& plan);
  bool check(const Variant& v, const std::vector<std::size_t>& checks);
  void emit(const Variant& v);
  int value(const Term& t) const { return t.var ? binding_[static_cast<std::size_t>(t.id)] : t.id; }
  void ground_args(const AtomTemplate& t, std::vector<int>& out) const {
    out.clear();
    for (const Term& a : t.args) out.push_back(value(a));
  }
  bool add_fact(int pred, const std::vector<int>& args);
  void commit();
  GroundTask build_task();
  // The phases of build_task().
  void number_facts(TaskBuild& b) const;
  std::uint32_t global_fact(const TaskBuild& b, const AtomTemplate& t,
                            const std::vector<int>& values);
  ActionDraft draft_of(const TaskBuild& b, const Variant& v, const int* values);
  void draft_actions(TaskBuild& b);
  void mark_initial_facts(TaskBuild& b) const;
  static void drop_constant_and_unreachable(TaskBuild& b);
  void number_task_atoms(TaskBuild& b, GroundTask& task) const;
  void add_task_actions(TaskBuild& b, GroundTask& task) const;
  void set_task_goal(const TaskBuild& b, GroundTask& task);

  /// Every 4096 calls: throws GroundingTimeout once max_time_s is over.
  void tick() {
    if ((++ticks_ & 4095u) != 0 || !(options_.max_time_s > 0)) return;
    const double s = std::chrono::duration<double>(Clock::now() - start_).count();
    if (s > options_.max_time_s) {
      throw GroundingTimeout("grounding did not finish within " +
                             std::to_string(options_.max_time_s) +
                             " s (GrounderOptions::max_time_s)");
    }
  }

  const Domain& domain_;
  const Problem& problem_;
  const GrounderOptions& options_;
  Clock::time_point start_;
  std::uint64_t ticks_ = 0;
  World w_;
  std::vector<PredFacts> facts_;
  std::vector<Variant> variants_;       ///< of the schemas
  std::vector<Variant> goal_variants_;  ///< of an or/exists goal
  Clause simple_goal_;
  bool goal_is_simple_ = false;
  bool goal_false_ = false;

  // join state
  std::vector<int> binding_;
  std::vector<int> key_;
  /// The join as an explicit stack (its depth is the number of precondition
  /// atoms, which the input sets): one frame per step, candidates drawn from
  /// [*next, *end) of an index list (below hi) or from the ids [id, hi).
  struct JoinFrame {
    const std::uint32_t* next = nullptr;
    const std::uint32_t* end = nullptr;
    std::size_t id = 0, hi = 0;
    bool from_list = false;
    std::size_t fresh_begin = 0;  ///< into join_fresh_: variables this step bound
  };
  std::vector<JoinFrame> join_frames_;
  std::vector<int> join_fresh_;                   ///< variables bound by the steps, in order
  std::vector<std::size_t> free_at_;              ///< enumerate_free(): position per free variable
  std::vector<std::size_t> non_ground_variants_;  ///< variants with variables in their join
  std::vector<std::size_t> missing_;       ///< ground-join variant: join atoms not committed yet
  std::vector<std::size_t> ready_ground_;  ///< ground-join variants to run in this layer
  std::size_t ground_atoms_ = 0;           ///< facts added (committed and pending)
  std::size_t ground_literals_ = 0;        ///< atoms of the instances emitted
  std::vector<std::size_t> dirty_;         ///< predicates with pending facts
  std::vector<std::size_t> fresh_;         ///< predicates with facts new in this layer
  std::size_t current_variant_ = 0;
  bool goal_pass_ = false;

  struct Instance {
    std::uint32_t variant;
    std::uint32_t offset;  ///< into instance_values_
  };
  std::vector<Instance> instances_;
  std::vector<Instance> goal_instances_;
  std::vector<int> instance_values_;
  std::size_t layers_ = 0;
};

void Grounder::load_init() {
  facts_.resize(w_.pred_names.size());
  for (std::size_t p = 0; p < facts_.size(); ++p) {
    facts_[p].arity = w_.pred_arity[p];
    facts_[p].index.resize(facts_[p].arity);
  }
  std::vector<int> args;
  for (const Atom& a : problem_.init) {
    const auto it = w_.pred_id.find(a.predicate);
    if (it == w_.pred_id.end())
      throw InputError("problem :init: undefined predicate '" + a.predicate + "'");
    if (w_.pred_arity[static_cast<std::size_t>(it->second)] != a.args.size()) {
      throw InputError("problem :init: predicate '" + a.predicate + "' takes " +
                       std::to_string(w_.pred_arity[static_cast<std::size_t>(it->second)]) +
                       " arguments, got " + std::to_string(a.args.size()));
    }
    args.clear();
    for (const std::string& name : a.args) {
      const auto o = w_.object_id.find(name);
      if (o == w_.object_id.end()) {
        throw InputError("problem :init: undefined object '" + name + "' in (" + a.predicate +
                         " ...)");
      }
      args.push_back(o->second);
    }
    add_fact(it->second, args);
  }
  commit();
  for (std::size_t p : fresh_) facts_[p].old_end = 0;  // layer 0: everything is new
}

bool Grounder::add_fact(int pred, const std::vector<int>& args) {
  PredFacts& f = facts_[static_cast<std::size_t>(pred)];
  if (f.ids.find(args) != f.ids.end()) return false;  // (emplace would allocate first)
  if (++ground_atoms_ > options_.max_ground_atoms) {
    throw GroundingLimitExceeded("grounding: more than " +
                                 std::to_string(options_.max_ground_atoms) +
                                 " reachable ground atoms (GrounderOptions::max_ground_atoms)");
  }
  if (f.pending_count() == 0) dirty_.push_back(static_cast<std::size_t>(pred));
  const std::uint32_t id = static_cast<std::uint32_t>(f.count + f.pending_count());
  f.ids.emplace(args, id);
  f.pending.insert(f.pending.end(), args.begin(), args.end());
  return true;
}

// Only the predicates that changed are visited: a layer costs what it adds.
void Grounder::commit() {
  for (std::size_t p : fresh_)
    facts_[p].old_end = facts_[p].cur_end;  // last layer's new facts are old now
  fresh_.clear();
  std::vector<int> key;
  for (std::size_t p : dirty_) {
    PredFacts& f = facts_[p];
    f.old_end = f.cur_end;
    const std::size_t n = f.pending_count();
    for (std::size_t k = 0; k < n; ++k) {
      const std::uint32_t id = static_cast<std::uint32_t>(f.count + k);
      for (std::size_t a = 0; a < f.arity; ++a)
        f.index[a][f.pending[k * f.arity + a]].push_back(id);
      if (f.waiting.empty()) continue;
      key.assign(f.pending.begin() + static_cast<std::ptrdiff_t>(k * f.arity),
                 f.pending.begin() + static_cast<std::ptrdiff_t>((k + 1) * f.arity));
      const auto w = f.waiting.find(key);
      if (w == f.waiting.end()) continue;
      for (std::uint32_t vi : w->second) {
        if (--missing_[vi] == 0) ready_ground_.push_back(vi);
      }
      f.waiting.erase(w);
    }
    f.args.insert(f.args.end(), f.pending.begin(), f.pending.end());
    f.pending.clear();
    f.count += n;
    f.cur_end = f.count;
    if (f.cur_end > f.old_end) fresh_.push_back(p);
  }
  dirty_.clear();
}

void Grounder::add_variants(int schema, const Condition& condition,
                            const std::vector<TypedName>& params, const std::string& where,
                            std::vector<Variant>& out) {
  std::vector<int> var_types;
  ConditionCompiler cc(w_, var_types, where, options_.max_disjuncts);
  for (const TypedName& p : params) {
    if (p.name.size() < 2 || p.name[0] != '?')
      cc.fail("parameter '" + p.name + "' is not a variable");
    const auto ti = w_.type_id.find(p.type);
    if (ti == w_.type_id.end())
      cc.fail("parameter " + p.name + " has the undefined type '" + p.type + "'");
    cc.bind(p.name, Term{true, static_cast<int>(var_types.size())});
    var_types.push_back(ti->second);
  }
  const Formula f = cc.compile(condition, true);
  std::vector<Clause> clauses = cc.dnf(f);

  // Effects: atoms over the parameters and constants.
  std::vector<AtomTemplate> add, del;
  if (schema >= 0) {
    const Action& a = domain_.actions[static_cast<std::size_t>(schema)];
    for (const auto& [list, out_list] : {std::pair{&a.add, &add}, std::pair{&a.del, &del}}) {
      for (const Atom& atom : *list) {
        Condition c = Condition::make_atom(atom);
        Formula lit = cc.compile(c, true);  // checks predicate, arity, names
        AtomTemplate t{lit.lit.pred, lit.lit.args};
        for (const Term& term : t.args) {
          if (term.var && static_cast<std::size_t>(term.id) >= params.size()) {
            cc.fail("effect (" + atom.predicate + " ...) uses a variable that is not a parameter");
          }
        }
        out_list->push_back(std::move(t));
      }
    }
  }
  for (const Clause& clause : clauses) {
    Variant v;
    v.schema = schema;
    v.params = params.size();
    v.add = add;
    v.del = del;
    if (make_variant(v, clause, var_types)) out.push_back(std::move(v));
  }
}

/// Simplifies a disjunct into a variant; false when it can never hold.
bool Grounder::make_variant(Variant& v, const Clause& clause_in,
                            const std::vector<int>& all_var_types) {
  Clause clause = clause_in;
  // (= ?x c) binds ?x; the rest of the equalities between objects are decided.
  std::vector<int> prebound(all_var_types.size(), -1);
  bool changed = true;
  while (changed) {
    changed = false;
    for (const Lit& l : clause) {
      if (!l.equality || !l.positive) continue;
      const Term a = l.args[0], b = l.args[1];
      if (a.var != b.var) {
        const Term var = a.var ? a : b;
        const Term obj = a.var ? b : a;
        const std::size_t vi = static_cast<std::size_t>(var.id);
        if (!w_.is_of_type(obj.id, all_var_types[vi])) {
          return false;
        }
        if (prebound[vi] >= 0 && prebound[vi] != obj.id) return false;
        if (prebound[vi] < 0) {
          prebound[vi] = obj.id;
          changed = true;
        }
      }
    }
    if (changed) {
      for (Lit& l : clause) {
        for (Term& t : l.args) {
          if (t.var && prebound[static_cast<std::size_t>(t.id)] >= 0) {
            t = Term{false, prebound[static_cast<std::size_t>(t.id)]};
          }
        }
      }
    }
  }
  std::sort(clause.begin(), clause.end());
  clause.erase(std::unique(clause.begin(), clause.end()), clause.end());
  Clause kept;
  std::vector<int> key;
  for (std::size_t i = 0; i < clause.size(); ++i) {
    const Lit& l = clause[i];
    // p and (not p) next to each other after sorting
    if (i + 1 < clause.size() && !l.equality && clause[i + 1].pred == l.pred &&
        clause[i + 1].args == l.args && !clause[i + 1].equality &&
        clause[i + 1].positive != l.positive) {
      return false;
    }
    const bool ground =
        std::none_of(l.args.begin(), l.args.end(), [](const Term& t) { return t.var; });
    if (l.equality) {
      if (l.args[0] == l.args[1]) {
        if (!l.positive) return false;
        continue;
      }
      if (ground) {
        if (l.positive) return false;  // two different objects
        continue;
      }
      kept.push_back(l);
      continue;
    }
    if (ground && !w_.fluent[static_cast<std::size_t>(l.pred)]) {
      key.clear();
      for (const Term& t : l.args) key.push_back(t.id);
      if (facts_[static_cast<std::size_t>(l.pred)].contains(key) != l.positive) return false;
      continue;
    }
    kept.push_back(l);
  }

  // Variables: the parameters, then the existential ones still in use.
  std::vector<int> remap(all_var_types.size(), -1);
  for (std::size_t i = 0; i < v.params; ++i) remap[i] = static_cast<int>(i);
  int next = static_cast<int>(v.params);
  for (const Lit& l : kept) {
    for (const Term& t : l.args) {
      if (t.var && remap[static_cast<std::size_t>(t.id)] < 0)
        remap[static_cast<std::size_t>(t.id)] = next++;
    }
  }
  v.var_types.assign(static_cast<std::size_t>(next), 0);
  v.prebound.assign(static_cast<std::size_t>(next), -1);
  for (std::size_t i = 0; i < all_var_types.size(); ++i) {
    if (remap[i] < 0) continue;
    v.var_types[static_cast<std::size_t>(remap[i])] = all_var_types[i];
    v.prebound[static_cast<std::size_t>(remap[i])] = prebound[i];
  }
  auto renamed = [&](std::vector<Term> args) {
    for (Term& t : args) {
      if (!t.var) continue;
      const std::size_t old = static_cast<std::size_t>(t.id);
      if (prebound[old] >= 0) {
        t = Term{false, prebound[old]};
      } else {
        t.id = remap[old];
      }
    }
    return args;
  };
  for (auto* list : {&v.add, &v.del}) {
    for (AtomTemplate& t : *list) t.args = renamed(t.args);
  }
  for (const Lit& l : kept) {
    std::vector<Term> args = renamed(l.args);
    if (l.equality) {
      Constraint c;
      c.kind = l.positive ? Constraint::Kind::Equal : Constraint::Kind::Different;
      c.a = args[0];
      c.b = args[1];
      v.constraints.push_back(std::move(c));
    } else if (l.positive) {
      v.join.push_back(AtomTemplate{l.pred, std::move(args)});
      v.join_fluent.push_back(w_.fluent[static_cast<std::size_t>(l.pred)]);
    } else if (w_.fluent[static_cast<std::size_t>(l.pred)]) {
      v.negative.push_back(AtomTemplate{l.pred, std::move(args)});
    } else {
      Constraint c;
      c.kind = Constraint::Kind::StaticAbsent;
      c.atom = AtomTemplate{l.pred, std::move(args)};
      v.constraints.push_back(std::move(c));
    }
  }
  plan_joins(v);
  return true;
}

std::vector<int> vars_of(const Constraint& c) {
  std::vector<int> out;
  auto add = [&](const Term& t) {
    if (t.var) out.push_back(t.id);
  };
  if (c.kind == Constraint::Kind::StaticAbsent) {
    for (const Term& t : c.atom.args) add(t);
  } else {
    add(c.a);
    add(c.b);
  }
  return out;
}

constexpr int kAllBound = 1 << 20;

/// Which variables a join plan has bound so far, and which constraints are
/// scheduled: a constraint is checked as soon as all its variables are bound.
class CheckSchedule {
 public:
  explicit CheckSchedule(const Variant& v)
      : v_(v), bound_(v.var_types.size(), 0), scheduled_(v.constraints.size(), 0) {
    for (std::size_t i = 0; i < bound_.size(); ++i) bound_[i] = v.prebound[i] >= 0;
  }
  bool bound(std::size_t x) const { return bound_[x] != 0; }
  void bind(std::size_t x) { bound_[x] = 1; }
  /// The constraints not scheduled yet whose variables are all bound now.
  void ready(std::vector<std::size_t>& into) {
    for (std::size_t c = 0; c < v_.constraints.size(); ++c) {
      if (scheduled_[c]) continue;
      const std::vector<int> vars = vars_of(v_.constraints[c]);
      if (std::all_of(vars.begin(), vars.end(),
                      [&](int x) { return bound_[static_cast<std::size_t>(x)]; })) {
        scheduled_[c] = 1;
        into.push_back(c);
      }
    }
  }
  /// The variables still unbound become the free ones, each with its checks.
  void schedule_free(JoinPlan& plan) {
    for (std::size_t x = 0; x < bound_.size(); ++x) {
      if (bound_[x]) continue;
      plan.free_vars.push_back(static_cast<int>(x));
      bound_[x] = 1;
      plan.free_checks.emplace_back();
      ready(plan.free_checks.back());
    }
  }

 private:
  const Variant& v_;
  std::vector<char> bound_;
  std::vector<char> scheduled_;
};

void Grounder::plan_joins(Variant& v) const {
  const std::size_t n = v.join.size();
  v.ground_join = std::all_of(v.join.begin(), v.join.end(), [](const AtomTemplate& a) {
    return std::none_of(a.args.begin(), a.args.end(), [](const Term& t) { return t.var; });
  });
  if (v.ground_join) {
    // Every step is a look-up and binds nothing: the atoms in order, any
    // number of them (time and memory linear in the atoms).
    JoinPlan plan;
    CheckSchedule schedule(v);
    schedule.ready(plan.initial_checks);
    for (std::size_t j = 0; j < n; ++j) plan.steps.push_back(JoinStep{j, 2, {}});
    schedule.schedule_free(plan);
    v.plans.push_back(std::move(plan));
    return;
  }
  // One plan per join atom, each ordering all of them: quadratic, hence the limit.
  if (n > options_.max_join_atoms) {
    const std::string where =
        v.schema >= 0 ? "action '" + domain_.actions[static_cast<std::size_t>(v.schema)].name + "'"
                      : "problem :goal";
    throw GroundingLimitExceeded(
        where + ": a disjunct of the condition has " + std::to_string(n) +
        " positive atoms and variables, more than " + std::to_string(options_.max_join_atoms) +
        " (GrounderOptions::max_join_atoms; a condition without variables has no such limit)");
  }
  for (std::size_t first = 0; first < n; ++first) {
    JoinPlan plan;
    CheckSchedule schedule(v);
    schedule.ready(plan.initial_checks);
    std::vector<char> used(n, 0);
    for (std::size_t s = 0; s < n; ++s) {
      std::size_t pick = first;
      if (s > 0) {
        // an atom with all arguments bound (a look-up) if there is one, else
        // the one with the most bound (or constant) arguments, static first
        int best = -1;
        for (std::size_t j = 0; j < n && best < kAllBound; ++j) {
          if (used[j]) continue;
          int score = 0;
          bool all = true;
          for (const Term& t : v.join[j].args) {
            const bool b = !t.var || schedule.bound(static_cast<std::size_t>(t.id));
            score += b ? 4 : 0;
            all = all && b;
          }
          if (all) score = kAllBound;
          if (!v.join_fluent[j]) score += 1;
          if (score > best) {
            best = score;
            pick = j;
          }
        }
      }
      used[pick] = 1;
      JoinStep step;
      step.atom = pick;
      step.range = pick < first ? 0 : pick == first ? 1 : 2;
      for (const Term& t : v.join[pick].args) {
        if (t.var) schedule.bind(static_cast<std::size_t>(t.id));
      }
      schedule.ready(step.checks);
      plan.steps.push_back(std::move(step));
    }
    schedule.schedule_free(plan);
    v.plans.push_back(std::move(plan));
  }
}

void Grounder::build_variants() {
  for (std::size_t i = 0; i < domain_.actions.size(); ++i) {
    const Action& a = domain_.actions[i];
    add_variants(static_cast<int>(i), a.precondition, a.parameters, "action '" + a.name + "'",
                 variants_);
  }
  // The goal: a plain conjunction of literals without variables, or goal actions.
  std::vector<Variant> goal;
  add_variants(-1, problem_.goal, {}, "problem :goal", goal);
  if (goal.empty()) {
    goal_false_ = true;
  } else if (goal.size() == 1 && goal.front().var_types.empty()) {
    goal_is_simple_ = true;
    goal_variants_ = std::move(goal);
  } else {
    goal_variants_ = std::move(goal);
  }
}

bool Grounder::check(const Variant& v, const std::vector<std::size_t>& checks) {
  for (std::size_t ci : checks) {
    const Constraint& c = v.constraints[ci];
    switch (c.kind) {
      case Constraint::Kind::Equal:
        if (value(c.a) != value(c.b)) return false;
        break;
      case Constraint::Kind::Different:
        if (value(c.a) == value(c.b)) return false;
        break;
      case Constraint::Kind::StaticAbsent:
        ground_args(c.atom, key_);
        if (facts_[static_cast<std::size_t>(c.atom.pred)].contains(key_)) return false;
        break;
    }
  }
  return true;
}

void Grounder::run_plan(std::size_t variant_index, const Variant& v, const JoinPlan& plan) {
  current_variant_ = variant_index;
  binding_.assign(v.var_types.size(), -1);
  for (std::size_t i = 0; i < binding_.size(); ++i) binding_[i] = v.prebound[i];
  if (!check(v, plan.initial_checks)) return;
  join(v, plan);
}

// Candidates of a step: the shortest index list of a bound argument, else the
// whole id range; an atom whose arguments are all bound is looked up.
void Grounder::open_step(const Variant& v, const JoinPlan& plan, std::size_t step) {
  JoinFrame& frame = join_frames_[step];
  frame = JoinFrame{};
  frame.fresh_begin = join_fresh_.size();
  const JoinStep& js = plan.steps[step];
  const AtomTemplate& atom = v.join[js.atom];
  const PredFacts& f = facts_[static_cast<std::size_t>(atom.pred)];
  const std::size_t lo = js.range == 1 ? f.old_end : 0;
  const std::size_t hi = js.range == 0 ? f.old_end : f.cur_end;
  if (lo >= hi) return;  // (id == hi: no candidate)
  const std::vector<std::uint32_t>* list = nullptr;
  bool all_bound = true;
  for (std::size_t p = 0; p < f.arity; ++p) {
    const int val = value(atom.args[p]);
    if (val < 0) {
      all_bound = false;
      continue;
    }
    const std::vector<std::uint32_t>* l = f.with(p, val);
    if (l == nullptr) return;  // no fact has this object here
    if (list == nullptr || l->size() < list->size()) list = l;
  }
  if (all_bound) {
    ground_args(atom, key_);
    const auto it = f.ids.find(key_);
    if (it != f.ids.end() && it->second >= lo && it->second < hi) {
      frame.id = it->second;
      frame.hi = it->second + std::size_t{1};
    }
    return;
  }
  if (list != nullptr) {
    // the list may grow only in commit(), never during a join
    frame.from_list = true;
    frame.next = list->data() +
                 (std::lower_bound(list->begin(), list->end(), static_cast<std::uint32_t>(lo)) -
                  list->begin());
    frame.end = list->data() + list->size();
    frame.hi = hi;
    return;
  }
  frame.id = lo;
  frame.hi = hi;
}

/// Binds the step's variables to fact `id` if it matches (types, constants,
/// values bound before); the new bindings are recorded in join_fresh_.
bool Grounder::bind_fact(const Variant& v, const AtomTemplate& atom, const PredFacts& f,
                         std::size_t id) {
  const int* args = f.fact(id);
  for (std::size_t p = 0; p < f.arity; ++p) {
    const Term& t = atom.args[p];
    if (!t.var) {
      if (t.id != args[p]) return false;
      continue;
    }
    int& b = binding_[static_cast<std::size_t>(t.id)];
    if (b >= 0) {
      if (b != args[p]) return false;
      continue;
    }
    if (!w_.is_of_type(args[p], v.var_types[static_cast<std::size_t>(t.id)])) return false;
    b = args[p];
    join_fresh_.push_back(t.id);
  }
  return true;
}

void Grounder::unbind_fresh(std::size_t from) {
  for (std::size_t k = from; k < join_fresh_.size(); ++k)
    binding_[static_cast<std::size_t>(join_fresh_[k])] = -1;
  join_fresh_.resize(from);
}

// Depth-first over the steps without recursion: a frame per step, advanced to
// its next matching candidate; past the last step the free variables are
// enumerated, and an exhausted frame returns to the one before.
void Grounder::join(const Variant& v, const JoinPlan& plan) {
  const std::size_t n = plan.steps.size();
  if (n == 0) {
    enumerate_free(v, plan);
    return;
  }
  if (join_frames_.size() < n) join_frames_.resize(n);
  join_fresh_.clear();
  open_step(v, plan, 0);
  std::size_t depth = 0;
  for (;;) {
    JoinFrame& frame = join_frames_[depth];
    const JoinStep& js = plan.steps[depth];
    const AtomTemplate& atom = v.join[js.atom];
    const PredFacts& f = facts_[static_cast<std::size_t>(atom.pred)];
    unbind_fresh(frame.fresh_begin);
    bool matched = false;
    for (;;) {
      std::size_t id = 0;
      if (frame.from_list) {
        if (frame.next == frame.end || *frame.next >= frame.hi) break;
        id = *frame.next++;
      } else {
        if (frame.id >= frame.hi) break;
        id = frame.id++;
      }
      tick();
      if (bind_fact(v, atom, f, id) && check(v, js.checks)) {
        matched = true;
        break;
      }
      unbind_fresh(frame.fresh_begin);
    }
    if (!matched) {
      if (depth == 0) return;
      --depth;
      continue;
    }
    if (depth + 1 == n) {
      enumerate_free(v, plan);  // then the next candidate of this step
      continue;
    }
    ++depth;
    open_step(v, plan, depth);
  }
}

// The free variables (in no join atom) over their types' objects, like an
// odometer (the last one fastest), without recursion.
void Grounder::enumerate_free(const Variant& v, const JoinPlan& plan) {
  const std::size_t n = plan.free_vars.size();
  if (n == 0) {
    emit(v);
    return;
  }
  free_at_.assign(n, 0);
  std::size_t k = 0;
  for (;;) {
    const std::size_t x = static_cast<std::size_t>(plan.free_vars[k]);
    const int type = v.var_types[x];
    const int* objects = w_.type_objects(type);
    const std::size_t count = w_.type_object_count(type);
    bool placed = false;
    while (free_at_[k] < count) {
      tick();
      binding_[x] = objects[free_at_[k]++];
      if (check(v, plan.free_checks[k])) {
        placed = true;
        break;
      }
    }
    if (!placed) {
      binding_[x] = -1;
      if (k == 0) return;
      --k;
      continue;
    }
    if (k + 1 == n) {
      emit(v);
      continue;
    }
    ++k;
    free_at_[k] = 0;
  }
}

void Grounder::emit(const Variant& v) {
  const std::size_t total = instances_.size() + goal_instances_.size();
  if (total >= options_.max_ground_actions) {
    const std::string what =
        v.schema >= 0 ? "action '" + domain_.actions[static_cast<std::size_t>(v.schema)].name + "'"
                      : "the goal";
    throw GroundingLimitExceeded("grounding " + what + ": more than " +
                                 std::to_string(options_.max_ground_actions) +
                                 " ground actions (GrounderOptions::max_ground_actions)");
  }
  ground_literals_ += v.join.size() + v.negative.size() + v.add.size() + v.del.size();
  if (ground_literals_ > options_.max_ground_literals) {
    throw GroundingLimitExceeded(
        "grounding: more than " + std::to_string(options_.max_ground_literals) +
        " atoms in the preconditions and effects of the ground actions together "
        "(GrounderOptions::max_ground_literals)");
  }
  Instance inst{static_cast<std::uint32_t>(current_variant_),
                static_cast<std::uint32_t>(instance_values_.size())};
  instance_values_.insert(instance_values_.end(), binding_.begin(), binding_.end());
  if (goal_pass_) {
    goal_instances_.push_back(inst);
    return;
  }
  instances_.push_back(inst);
  for (const AtomTemplate& t : v.add) {
    ground_args(t, key_);
    add_fact(t.pred, key_);
  }
}

// A layer costs what is new in it: variants without variables in their
// join wait (missing_, PredFacts::waiting) until their last atom is
// committed and run once; those with variables run once per join atom whose
// predicate has new facts.
void Grounder::explore() {
  missing_.assign(variants_.size(), 0);
  for (std::size_t vi = 0; vi < variants_.size(); ++vi) {
    const Variant& v = variants_[vi];
    if (v.join.empty()) {
      ready_ground_.push_back(vi);
      continue;
    }
    if (!v.ground_join) {
      non_ground_variants_.push_back(vi);
      continue;
    }
    for (const AtomTemplate& a : v.join) {
      ground_args(a, key_);
      PredFacts& f = facts_[static_cast<std::size_t>(a.pred)];
      if (f.ids.count(key_)) continue;  // committed in load_init()
      ++missing_[vi];
      f.waiting[key_].push_back(static_cast<std::uint32_t>(vi));
    }
    if (missing_[vi] == 0) ready_ground_.push_back(vi);
  }
  std::vector<std::size_t> ready;
  for (layers_ = 0;; ++layers_) {
    ready.swap(ready_ground_);
    ready_ground_.clear();
    for (std::size_t vi : ready) run_plan(vi, variants_[vi], variants_[vi].plans.front());
    for (std::size_t vi : non_ground_variants_) {
      const Variant& v = variants_[vi];
      for (std::size_t i = 0; i < v.join.size(); ++i) {
        const PredFacts& f = facts_[static_cast<std::size_t>(v.join[i].pred)];
        if (f.cur_end > f.old_end) run_plan(vi, v, v.plans[i]);
      }
    }
    if (dirty_.empty()) break;
    commit();
  }
  ++layers_;
  // The goal's variants against everything reachable (one pass, all atoms new).
  goal_pass_ = true;
  for (PredFacts& f : facts_) f.old_end = 0;
  if (!goal_is_simple_) {
    for (std::size_t vi = 0; vi < goal_variants_.size(); ++vi) {
      run_plan(vi, goal_variants_[vi], goal_variants_[vi].plans.front());
    }
  }
}

// build_task(): the explored facts and instances become the GroundTask, phase
// by phase (fact ids, drafted actions, initial facts, constant and
// unreachable atoms pruned, task atoms, actions, goal).
GroundTask Grounder::build_task() {
  GroundTask task;
  TaskBuild b;
  number_facts(b);
  draft_actions(b);
  mark_initial_facts(b);
  drop_constant_and_unreachable(b);
  number_task_atoms(b, task);
  add_task_actions(b, task);
  for (std::size_t g = 0; g < b.total; ++g) {
    if (b.init[g] && b.id_of[g] != kNoFact) task.init.push_back(b.id_of[g]);
  }
  std::sort(task.init.begin(), task.init.end());
  set_task_goal(b, task);
  task.statistics.schemas = domain_.actions.size();
  task.statistics.static_predicates =
      static_cast<std::size_t>(std::count(w_.fluent.begin(), w_.fluent.end(), 0));
  task.statistics.relaxed_layers = layers_;
  return task;
}

void Grounder::number_facts(TaskBuild& b) const {
  // Global ids for the facts of fluent predicates (+1 for the goal atom).
  b.offset.assign(facts_.size(), 0);
  std::size_t n = 0;
  for (std::size_t p = 0; p < facts_.size(); ++p) {
    b.offset[p] = n;
    if (w_.fluent[p]) n += facts_[p].count;
  }
  b.goal_actions = !goal_is_simple_ && !goal_false_;
  b.goal_fact = static_cast<std::uint32_t>(n);
  b.total = n + (b.goal_actions ? 1 : 0);
}

std::uint32_t Grounder::global_fact(const TaskBuild& b, const AtomTemplate& t,
                                    const std::vector<int>& values) {
  key_.clear();
  for (const Term& a : t.args)
    key_.push_back(a.var ? values[static_cast<std::size_t>(a.id)] : a.id);
  const PredFacts& f = facts_[static_cast<std::size_t>(t.pred)];
  const auto it = f.ids.find(key_);
  if (it == f.ids.end()) return kNoFact;
  return static_cast<std::uint32_t>(b.offset[static_cast<std::size_t>(t.pred)] + it->second);
}

ActionDraft Grounder::draft_of(const TaskBuild& b, const Variant& v, const int* values_ptr) {
  const std::vector<int> values(values_ptr, values_ptr + v.var_types.size());
  ActionDraft d;
  d.schema = v.schema;
  d.args.assign(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(v.params));
  d.pre.reserve(v.join.size());
  d.neg.reserve(v.negative.size() + 1);  // (+ the goal atom)
  d.add.reserve(v.add.size() + 1);
  d.del.reserve(v.del.size());
  for (std::size_t j = 0; j < v.join.size(); ++j) {
    if (v.join_fluent[j]) d.pre.push_back(global_fact(b, v.join[j], values));
  }
  for (const AtomTemplate& t : v.negative) {
    const std::uint32_t g = global_fact(b, t, values);
    if (g != kNoFact) d.neg.push_back(g);  // an unreachable atom is always false
  }
  for (const AtomTemplate& t : v.add) d.add.push_back(global_fact(b, t, values));
  for (const AtomTemplate& t : v.del) {
    const std::uint32_t g = global_fact(b, t, values);
    if (g != kNoFact) d.del.push_back(g);
  }
  sort_unique(d.pre);
  sort_unique(d.neg);
  sort_unique(d.add);
  sort_unique(d.del);
  // delete-then-add: an atom both deleted and added ends up true
  d.del.erase(std::remove_if(d.del.begin(), d.del.end(),
                             [&](std::uint32_t g) {
                               return std::binary_search(d.add.begin(), d.add.end(), g);
                             }),
              d.del.end());
  d.dropped = std::any_of(d.neg.begin(), d.neg.end(), [&](std::uint32_t g) {
    return std::binary_search(d.pre.begin(), d.pre.end(), g);
  });
  return d;
}

void Grounder::draft_actions(TaskBuild& b) {
  b.drafts.reserve(instances_.size() + goal_instances_.size());
  for (const Instance& inst : instances_) {
    b.drafts.push_back(draft_of(b, variants_[inst.variant], instance_values_.data() + inst.offset));
  }
  for (const Instance& inst : goal_instances_) {
    ActionDraft d =
        draft_of(b, goal_variants_[inst.variant], instance_values_.data() + inst.offset);
    d.add.push_back(b.goal_fact);
    b.drafts.push_back(std::move(d));
  }
}

void Grounder::mark_initial_facts(TaskBuild& b) const {
  b.init.assign(b.total, 0);
  std::vector<int> args;
  for (const Atom& a : problem_.init) {
    const int p = w_.pred_id.at(a.predicate);
    if (!w_.fluent[static_cast<std::size_t>(p)]) continue;
    args.clear();
    for (const std::string& name : a.args) args.push_back(w_.object_id.at(name));
    b.init[b.offset[static_cast<std::size_t>(p)] +
           facts_[static_cast<std::size_t>(p)].ids.at(args)] = 1;
  }
}

namespace {

bool in_sorted(const std::vector<std::uint32_t>& sorted, std::uint32_t g) {
  return std::binary_search(sorted.begin(), sorted.end(), g);
}

}  // namespace

// Constant and unreachable atoms, until nothing changes. Only effects that
// can change the state count: deleting an atom the action needs false, or
// adding one it needs true or that is constant-true, changes nothing. An
// action that can change nothing is dropped (no plan needs it, and the
// search rejects operators without effects).
void Grounder::drop_constant_and_unreachable(TaskBuild& b) {
  std::vector<char> added(b.total), deleted(b.total);
  b.constant.assign(b.total, 0);
  b.unreachable.assign(b.total, 0);
  std::vector<char>& constant = b.constant;
  std::vector<char>& unreachable = b.unreachable;
  for (bool changed = true; changed;) {
    changed = false;
    std::fill(added.begin(), added.end(), 0);
    std::fill(deleted.begin(), deleted.end(), 0);
    for (const ActionDraft& d : b.drafts) {
      if (d.dropped) continue;
      for (std::uint32_t g : d.add) {
        if (!in_sorted(d.pre, g) && !constant[g]) added[g] = 1;
      }
      for (std::uint32_t g : d.del) {
        if (!in_sorted(d.neg, g)) deleted[g] = 1;
      }
    }
    for (std::size_t g = 0; g < b.total; ++g) {
      const char c = b.init[g] && !deleted[g];
      const char u = !b.init[g] && !added[g];
      changed = changed || c != constant[g] || u != unreachable[g];
      constant[g] = c;
      unreachable[g] = u;
    }
    for (ActionDraft& d : b.drafts) {
      if (d.dropped) continue;
      const bool impossible = std::any_of(d.pre.begin(), d.pre.end(),
                                          [&](std::uint32_t g) { return unreachable[g] != 0; }) ||
                              std::any_of(d.neg.begin(), d.neg.end(),
                                          [&](std::uint32_t g) { return constant[g] != 0; });
      const bool changes =
          std::any_of(d.add.begin(), d.add.end(),
                      [&](std::uint32_t g) { return !in_sorted(d.pre, g) && !constant[g]; }) ||
          std::any_of(d.del.begin(), d.del.end(),
                      [&](std::uint32_t g) { return !in_sorted(d.neg, g) && !unreachable[g]; });
      if (impossible || !changes) {
        d.dropped = true;
        changed = true;
      }
    }
  }
}

void Grounder::number_task_atoms(TaskBuild& b, GroundTask& task) const {
  // The task's atoms: fluent facts that are neither constant nor unreachable, sorted.
  std::vector<std::pair<Atom, std::uint32_t>> kept;
  std::size_t reachable = 0, constants = 0;
  for (std::size_t p = 0; p < facts_.size(); ++p) {
    if (!w_.fluent[p]) continue;
    const PredFacts& f = facts_[p];
    for (std::size_t i = 0; i < f.count; ++i) {
      const std::uint32_t g = static_cast<std::uint32_t>(b.offset[p] + i);
      ++reachable;
      if (b.constant[g]) ++constants;
      if (b.constant[g] || b.unreachable[g]) continue;
      Atom a;
      a.predicate = w_.pred_names[p];
      for (std::size_t k = 0; k < f.arity; ++k)
        a.args.push_back(w_.object_names[static_cast<std::size_t>(f.fact(i)[k])]);
      kept.emplace_back(std::move(a), g);
    }
  }
  if (b.goal_actions && !b.unreachable[b.goal_fact])
    kept.emplace_back(Atom{kGoalAtomPredicate, {}}, b.goal_fact);
  std::sort(kept.begin(), kept.end(),
            [](const auto& x, const auto& y) { return x.first < y.first; });
  b.id_of.assign(b.total, kNoFact);
  for (std::size_t i = 0; i < kept.size(); ++i) {
    b.id_of[kept[i].second] = static_cast<std::uint32_t>(i);
    task.atoms.push_back(std::move(kept[i].first));
  }
  task.statistics.reachable_atoms = reachable;
  task.statistics.constant_atoms = constants;
  if (b.goal_actions && b.id_of[b.goal_fact] != kNoFact) b.goal_atom = b.id_of[b.goal_fact];
}

void Grounder::add_task_actions(TaskBuild& b, GroundTask& task) const {
  // Constant-true and unreachable atoms have no id: a constant-true
  // precondition holds, an unreachable atom is false (and no live action
  // needs it true), adding a constant-true atom changes nothing.
  auto map_ids = [&](const std::vector<std::uint32_t>& in) {
    std::vector<AtomId> out;
    for (std::uint32_t g : in) {
      if (b.id_of[g] != kNoFact) out.push_back(b.id_of[g]);
    }
    std::sort(out.begin(), out.end());
    return out;
  };
  std::vector<ActionDraft>& drafts = b.drafts;
  // Actions, sorted by schema then arguments, duplicates (same everything) removed.
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < drafts.size(); ++i) {
    if (!drafts[i].dropped) order.push_back(i);
  }
  for (std::size_t i : order) {
    ActionDraft& d = drafts[i];
    d.pre = map_ids(d.pre);
    d.neg = map_ids(d.neg);
    d.add = map_ids(d.add);
    d.del = map_ids(d.del);
  }
  auto schema_rank = [](int s) { return s < 0 ? INT32_MAX : s; };
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) {
    const ActionDraft& x = drafts[i];
    const ActionDraft& y = drafts[j];
    if (x.schema != y.schema) return schema_rank(x.schema) < schema_rank(y.schema);
    if (x.args != y.args) return x.args < y.args;
    if (x.pre != y.pre) return x.pre < y.pre;
    if (x.neg != y.neg) return x.neg < y.neg;
    if (x.add != y.add) return x.add < y.add;
    return x.del < y.del;
  });
  order.erase(std::unique(order.begin(), order.end(),
                          [&](std::size_t i, std::size_t j) {
                            const ActionDraft& x = drafts[i];
                            const ActionDraft& y = drafts[j];
                            return x.schema == y.schema && x.args == y.args && x.pre == y.pre &&
                                   x.neg == y.neg && x.add == y.add && x.del == y.del;
                          }),
              order.end());
  task.statistics.actions_per_schema.assign(domain_.actions.size(), 0);
  task.actions.reserve(order.size());
  for (std::size_t i : order) {
    ActionDraft& d = drafts[i];
    GroundAction a;
    if (d.schema >= 0) {
      a.name = domain_.actions[static_cast<std::size_t>(d.schema)].name;
      ++task.statistics.actions_per_schema[static_cast<std::size_t>(d.schema)];
      if (b.goal_atom)
        d.neg.insert(std::lower_bound(d.neg.begin(), d.neg.end(), *b.goal_atom), *b.goal_atom);
    } else {
      a.name = kGoalActionName;
      ++task.statistics.goal_actions;
    }
    for (int o : d.args) a.args.push_back(w_.object_names[static_cast<std::size_t>(o)]);
    a.pre = std::move(d.pre);
    a.pre_negative = std::move(d.neg);
    a.add = std::move(d.add);
    a.del = std::move(d.del);
    task.actions.push_back(std::move(a));
  }
}

void Grounder::set_task_goal(const TaskBuild& b, GroundTask& task) {
  auto unsolvable = [&](std::string why) {
    task.solvable = false;
    task.unsolvable_reason = std::move(why);
  };
  auto fact_text = [&](int pred, const std::vector<Term>& args) {
    std::string out = "(" + w_.pred_names[static_cast<std::size_t>(pred)];
    for (const Term& t : args) out += " " + w_.object_names[static_cast<std::size_t>(t.id)];
    return out + ")";
  };
  if (goal_false_) {
    unsolvable(
        "the goal can never hold: each of its disjuncts needs an atom that no action changes and "
        ":init does not have (or the reverse), or contradicts itself");
  } else if (goal_is_simple_) {
    // Without variables, equalities and static atoms were decided in
    // make_variant(): what is left are fluent atoms.
    const Variant& g = goal_variants_.front();
    const std::vector<int> none;
    for (const AtomTemplate& t : g.join) {
      if (!task.solvable) break;
      const std::uint32_t fact = global_fact(b, t, none);
      if (fact == kNoFact || b.unreachable[fact]) {
        unsolvable("the goal atom " + fact_text(t.pred, t.args) +
                   " is not reachable (not even ignoring deletes)");
      } else if (b.id_of[fact] != kNoFact) {
        task.goal.push_back(b.id_of[fact]);
      }
    }
    for (const AtomTemplate& t : g.negative) {
      if (!task.solvable) break;
      const std::uint32_t fact = global_fact(b, t, none);
      if (fact == kNoFact || b.unreachable[fact]) continue;
      if (b.constant[fact]) {
        unsolvable("the goal requires (not " + fact_text(t.pred, t.args) +
                   ") but it holds initially and no reachable action deletes it");
      } else {
        task.goal_negative.push_back(b.id_of[fact]);
      }
    }
    std::sort(task.goal.begin(), task.goal.end());
    std::sort(task.goal_negative.begin(), task.goal_negative.end());
  } else if (!b.goal_atom) {
    unsolvable("no disjunct of the goal is reachable (not even ignoring deletes)");
  } else {
    // (A goal action without preconditions means the goal always holds: the
    // plan is that one step, which is no PDDL step.)
    task.goal_atom = b.goal_atom;
    task.goal.push_back(*b.goal_atom);
  }
}

GroundTask Grounder::run() {
  load_init();
  build_variants();
  explore();
  return build_task();
}

}  // namespace

GroundTask ground(const Domain& domain, const Problem& problem, const GrounderOptions& options) {
  const auto start = Clock::now();
  GroundTask task = Grounder(domain, problem, options).run();
  task.statistics.time_s = std::chrono::duration<double>(Clock::now() - start).count();
  return task;
}

}  // namespace foon::pddl
