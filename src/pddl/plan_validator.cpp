// Plan validation by replay: the state is a hash set of ground atoms (keys
// "pred a b"), conditions are evaluated recursively under a variable binding,
// and a failed condition is explained by descending into the first part that
// does not hold (see explain()).
#include "foon/pddl/plan_validator.hpp"

#include <algorithm>
#include <unordered_map>
#include <unordered_set>
#include <utility>

namespace foon::pddl {
namespace {

std::string lower(std::string s) {
  for (char& c : s) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return s;
}

std::string step_text_of(const PlanStep& step) {
  std::string out = "(" + step.action;
  for (const auto& a : step.args) out += " " + a;
  return out + ")";
}

std::string atom_text(const Atom& atom) {
  std::string out = "(" + atom.predicate;
  for (const auto& a : atom.args) out += " " + a;
  return out + ")";
}

/// Variable -> value, innermost binding last (so shadowing works).
class Binding {
 public:
  void push(const std::string& variable, const std::string& value) {
    entries_.emplace_back(&variable, &value);
  }
  void pop(std::size_t n = 1) { entries_.resize(entries_.size() - n); }
  /// Rebinds the entry at `index` (as counted by size()) to another value.
  void set(std::size_t index, const std::string& value) { entries_[index].second = &value; }
  std::size_t size() const { return entries_.size(); }
  /// The value of a variable, the term itself for a name or an unbound variable.
  const std::string& resolve(const std::string& term) const {
    if (term.empty() || term[0] != '?') return term;
    for (auto it = entries_.rbegin(); it != entries_.rend(); ++it) {
      if (*it->first == term) return *it->second;
    }
    return term;
  }

 private:
  std::vector<std::pair<const std::string*, const std::string*>> entries_;
};

using State = std::unordered_set<std::string>;

void append_key(std::string& key, const Atom& atom, const Binding& b) {
  key.clear();
  key += atom.predicate;
  for (const auto& a : atom.args) {
    key += ' ';
    key += b.resolve(a);
  }
}

Atom ground(const Atom& atom, const Binding& b) {
  Atom out;
  out.predicate = atom.predicate;
  out.args.reserve(atom.args.size());
  for (const auto& a : atom.args) out.args.push_back(b.resolve(a));
  return out;
}

Atom atom_of_key(const std::string& key) {
  Atom atom;
  std::size_t start = 0;
  bool first = true;
  for (;;) {
    const std::size_t sp = key.find(' ', start);
    std::string part = key.substr(start, sp == std::string::npos ? std::string::npos : sp - start);
    if (first)
      atom.predicate = std::move(part);
    else
      atom.args.push_back(std::move(part));
    first = false;
    if (sp == std::string::npos) break;
    start = sp + 1;
  }
  return atom;
}

/// PDDL text of a condition with the bound variables replaced by their values.
void write_condition(std::string& out, const Condition& c, Binding& b) {
  using K = Condition::Kind;
  switch (c.kind) {
    case K::True:
      out += "(and)";
      return;
    case K::Atom:
      out += atom_text(ground(c.atom, b));
      return;
    case K::Equals:
      out += "(= " + b.resolve(c.atom.args.at(0)) + " " + b.resolve(c.atom.args.at(1)) + ")";
      return;
    case K::Not:
    case K::And:
    case K::Or:
      out += c.kind == K::Not ? "(not" : c.kind == K::And ? "(and" : "(or";
      for (const auto& child : c.children) {
        out += ' ';
        write_condition(out, child, b);
      }
      out += ')';
      return;
    case K::Exists: {
      out += "(exists (";
      for (std::size_t i = 0; i < c.variables.size(); ++i) {
        if (i) out += ' ';
        out += c.variables[i].name;
        if (!c.variables[i].type.empty()) out += " - " + c.variables[i].type;
        b.push(c.variables[i].name, c.variables[i].name);  // not substituted inside
      }
      out += ")";
      for (const auto& child : c.children) {
        out += ' ';
        write_condition(out, child, b);
      }
      out += ')';
      b.pop(c.variables.size());
      return;
    }
  }
}

std::string condition_text(const Condition& c, Binding& b, bool negate) {
  std::string out;
  if (negate) out += "(not ";
  write_condition(out, c, b);
  if (negate) out += ')';
  return out;
}

void collect_exists_types(const Condition& c, std::unordered_set<std::string>& types) {
  for (const auto& v : c.variables) types.insert(v.type);
  for (const auto& child : c.children) collect_exists_types(child, types);
}

struct Explanation {
  std::string condition;
  bool no_alternative = false;
  std::vector<GroundLiteral> literals;
  bool exists = false;           ///< the failed choice is an exists
  std::string exists_variables;  ///< "?t ?l" for the message
};

}  // namespace

std::string_view to_string(PlanFailure failure) {
  switch (failure) {
    case PlanFailure::None:
      return "none";
    case PlanFailure::UnknownAction:
      return "unknown-action";
    case PlanFailure::WrongArity:
      return "wrong-arity";
    case PlanFailure::UnknownObject:
      return "unknown-object";
    case PlanFailure::TypeMismatch:
      return "type-mismatch";
    case PlanFailure::PreconditionFailed:
      return "precondition-failed";
    case PlanFailure::GoalNotReached:
      return "goal-not-reached";
  }
  return "unknown";
}

std::string GroundLiteral::text() const {
  const std::string a = atom.predicate == "=" && atom.args.size() == 2
                            ? "(= " + atom.args[0] + " " + atom.args[1] + ")"
                            : atom_text(atom);
  return positive ? a : "(not " + a + ")";
}

struct PlanValidator::Impl {
  std::vector<Action> actions;
  std::unordered_map<std::string, std::size_t> action_index;
  /// The declared types in depth-first order from `object` (""): u is t or
  /// below it exactly when span[t].first <= span[u].first < span[t].second.
  /// Types on a cycle have no span.
  std::unordered_map<std::string, std::pair<std::size_t, std::size_t>> type_span;
  std::vector<TypedName> objects;  ///< constants, then problem objects
  std::unordered_map<std::string, std::string> object_type;
  std::unordered_map<std::string, std::vector<const std::string*>> objects_of_type;
  State initial;
  Condition goal;

  bool is_subtype(const std::string& type, const std::string& of) const {
    if (of.empty() || type == of) return true;
    const auto t = type_span.find(type);
    const auto o = type_span.find(of);
    if (t == type_span.end() || o == type_span.end()) return false;
    return o->second.first <= t->second.first && t->second.first < o->second.second;
  }

  /// Objects of `type` or a subtype (every type the domain and problem
  /// mention is indexed; any other type has no objects).
  const std::vector<const std::string*>& candidates(const std::string& type) const {
    static const std::vector<const std::string*> none;
    const auto it = objects_of_type.find(type);
    return it != objects_of_type.end() ? it->second : none;
  }

  bool holds(const Condition& c, Binding& b, const State& s, std::string& key) const {
    using K = Condition::Kind;
    switch (c.kind) {
      case K::True:
        return true;
      case K::Atom:
        append_key(key, c.atom, b);
        return s.count(key) > 0;
      case K::Equals:
        return c.atom.args.size() == 2 && b.resolve(c.atom.args[0]) == b.resolve(c.atom.args[1]);
      case K::Not:
        return !c.children.empty() && !holds(c.children.front(), b, s, key);
      case K::And:
        for (const auto& child : c.children) {
          if (!holds(child, b, s, key)) return false;
        }
        return true;
      case K::Or:
        for (const auto& child : c.children) {
          if (holds(child, b, s, key)) return true;
        }
        return false;
      case K::Exists:
        return !c.children.empty() && exists(c, b, s, key, nullptr);
    }
    return false;
  }

  /// Tries the bindings of c.variables (the last one varying fastest, like an
  /// odometer: any number of variables without recursion); on success, when
  /// `witness` is set, leaves the satisfying values pushed on `b` (and adds
  /// how many to *witness).
  bool exists(const Condition& c, Binding& b, const State& s, std::string& key,
              std::size_t* witness) const {
    const std::size_t n = c.variables.size();
    std::vector<const std::vector<const std::string*>*> lists(n);
    for (std::size_t i = 0; i < n; ++i) {
      lists[i] = &candidates(c.variables[i].type);
      if (lists[i]->empty()) return false;
    }
    const std::size_t mark = b.size();
    for (std::size_t i = 0; i < n; ++i) b.push(c.variables[i].name, *lists[i]->front());
    std::vector<std::size_t> at(n, 0);
    for (;;) {
      if (holds(c.children.front(), b, s, key)) {
        if (witness)
          *witness += n;
        else
          b.pop(n);
        return true;
      }
      std::size_t i = n;
      for (;;) {
        if (i == 0) {
          b.pop(n);
          return false;
        }
        --i;
        const bool carry = ++at[i] == lists[i]->size();
        if (carry) at[i] = 0;
        b.set(mark + i, *(*lists[i])[at[i]]);
        if (!carry) break;
      }
    }
  }

  /// Precondition: holds(c) != want. Finds the part that is to blame.
  void explain(const Condition& c, bool want, Binding& b, const State& s, Explanation& out) const {
    using K = Condition::Kind;
    std::string key;
    switch (c.kind) {
      case K::True:
        out.condition = condition_text(c, b, !want);
        return;
      case K::Atom:
      case K::Equals: {
        GroundLiteral lit;
        lit.atom = ground(c.atom, b);
        if (c.kind == K::Equals) lit.atom.predicate = "=";
        lit.positive = want;
        out.condition = lit.text();
        out.literals.push_back(std::move(lit));
        return;
      }
      case K::Not:
        if (!c.children.empty()) explain(c.children.front(), !want, b, s, out);
        return;
      case K::And:
      case K::Or: {
        const bool conjunctive = (c.kind == K::And) == want;
        if (conjunctive) {
          for (const auto& child : c.children) {
            if (holds(child, b, s, key) != want) {
              explain(child, want, b, s, out);
              return;
            }
          }
          return;
        }
        out.condition = condition_text(c, b, !want);
        out.no_alternative = true;
        for (const auto& child : c.children) {
          Explanation sub;
          explain(child, want, b, s, sub);
          if (!sub.literals.empty()) out.literals.push_back(sub.literals.front());
        }
        return;
      }
      case K::Exists: {
        if (want) {
          out.condition = condition_text(c, b, false);
          out.no_alternative = true;
          out.exists = true;
          for (const auto& v : c.variables) {
            out.exists_variables += (out.exists_variables.empty() ? "" : " ") + v.name;
          }
          return;
        }
        std::size_t pushed = 0;
        if (!c.children.empty() && exists(c, b, s, key, &pushed)) {
          explain(c.children.front(), false, b, s, out);
          b.pop(pushed);
        }
        return;
      }
    }
  }

  std::string describe(const Explanation& e) const {
    if (!e.no_alternative) return e.condition + " does not hold";
    if (e.exists)
      return e.condition + " does not hold: no objects for " + e.exists_variables + " make it true";
    return e.condition + " does not hold: no alternative holds";
  }
};

PlanValidator::PlanValidator(const Domain& domain, const Problem& problem) {
  auto impl = std::make_shared<Impl>();
  impl->actions = domain.actions;
  for (std::size_t i = 0; i < impl->actions.size(); ++i) {
    impl->action_index.emplace(impl->actions[i].name, i);
  }
  {
    // Depth-first numbering with an explicit stack (a chain of types is as
    // deep as it is long).
    std::unordered_map<std::string, std::vector<const std::string*>> children;
    for (const auto& t : domain.types) {
      if (!t.name.empty()) children[t.type].push_back(&t.name);
    }
    static const std::string root;
    std::vector<std::pair<const std::string*, std::size_t>> stack{{&root, 0}};
    std::size_t counter = 0;
    impl->type_span[root].first = counter++;
    while (!stack.empty()) {
      auto& [type, next] = stack.back();
      const auto it = children.find(*type);
      if (it != children.end() && next < it->second.size()) {
        const std::string* child = it->second[next++];
        if (impl->type_span.count(*child)) continue;  // declared twice
        impl->type_span[*child].first = counter++;
        stack.emplace_back(child, 0);
      } else {
        impl->type_span[*type].second = counter;
        stack.pop_back();
      }
    }
  }
  for (const auto& c : domain.constants) {
    if (impl->object_type.emplace(c.name, c.type).second) impl->objects.push_back(c);
  }
  for (const auto& o : problem.objects) {
    if (impl->object_type.emplace(o.name, o.type).second) impl->objects.push_back(o);
  }
  // Candidate objects per type of an exists variable (the only use).
  std::unordered_set<std::string> types = {""};
  for (const auto& a : domain.actions) collect_exists_types(a.precondition, types);
  collect_exists_types(problem.goal, types);
  for (const auto& t : types) {
    auto& list = impl->objects_of_type[t];
    for (const auto& o : impl->objects) {
      if (impl->is_subtype(o.type, t)) list.push_back(&o.name);
    }
  }
  Binding none;
  std::string key;
  for (const auto& a : problem.init) {
    append_key(key, a, none);
    impl->initial.insert(key);
  }
  impl->goal = problem.goal;
  impl_ = std::move(impl);
}

PlanValidation PlanValidator::validate(const std::vector<PlanStep>& steps) const {
  const Impl& im = *impl_;
  PlanValidation r;
  State state = im.initial;
  std::string key;

  auto finish_state = [&]() {
    r.final_state.reserve(state.size());
    for (const auto& k : state) r.final_state.push_back(atom_of_key(k));
    std::sort(r.final_state.begin(), r.final_state.end());
  };
  auto fail_step = [&](std::size_t i, PlanFailure f, const std::string& text,
                       const std::string& what) {
    r.valid = false;
    r.failure = f;
    r.step = i;
    r.step_text = text;
    r.message = "step " + std::to_string(i + 1) + " " + text + ": " + what;
    finish_state();
    return r;
  };

  for (std::size_t i = 0; i < steps.size(); ++i) {
    PlanStep step;
    step.action = lower(steps[i].action);
    for (const auto& a : steps[i].args) step.args.push_back(lower(a));
    const std::string text = step_text_of(step);

    const auto ait = im.action_index.find(step.action);
    if (ait == im.action_index.end()) {
      return fail_step(i, PlanFailure::UnknownAction, text, "unknown action '" + step.action + "'");
    }
    const Action& action = im.actions[ait->second];
    if (action.parameters.size() != step.args.size()) {
      const std::size_t n = action.parameters.size();
      return fail_step(i, PlanFailure::WrongArity, text,
                       "action '" + action.name + "' takes " + std::to_string(n) +
                           (n == 1 ? " argument" : " arguments") + ", not " +
                           std::to_string(step.args.size()));
    }
    Binding b;
    for (std::size_t k = 0; k < step.args.size(); ++k) {
      const auto& arg = step.args[k];
      const auto& param = action.parameters[k];
      const auto oit = im.object_type.find(arg);
      if (oit == im.object_type.end()) {
        return fail_step(i, PlanFailure::UnknownObject, text,
                         "unknown object '" + arg + "' (argument " + std::to_string(k + 1) + ")");
      }
      if (!im.is_subtype(oit->second, param.type)) {
        const std::string is = oit->second.empty() ? "object" : oit->second;
        return fail_step(i, PlanFailure::TypeMismatch, text,
                         "argument " + std::to_string(k + 1) + " '" + arg + "' is of type '" + is +
                             "', not '" + param.type + "' (parameter " + param.name + ")");
      }
      b.push(param.name, arg);
    }
    if (!im.holds(action.precondition, b, state, key)) {
      Explanation e;
      im.explain(action.precondition, true, b, state, e);
      r.failed_condition = e.condition;
      r.no_alternative_holds = e.no_alternative;
      r.failed_literals = e.literals;
      return fail_step(i, PlanFailure::PreconditionFailed, text, "precondition " + im.describe(e));
    }
    for (const auto& d : action.del) {
      append_key(key, d, b);
      state.erase(key);
    }
    for (const auto& a : action.add) {
      append_key(key, a, b);
      state.insert(key);
    }
  }

  r.step = steps.size();
  Binding none;
  if (!im.holds(im.goal, none, state, key)) {
    Explanation e;
    im.explain(im.goal, true, none, state, e);
    r.valid = false;
    r.failure = PlanFailure::GoalNotReached;
    r.failed_condition = e.condition;
    r.no_alternative_holds = e.no_alternative;
    r.failed_literals = e.literals;
    const std::size_t n = steps.size();
    r.message = "goal not reached after " + std::to_string(n) + (n == 1 ? " step" : " steps") +
                ": " + im.describe(e);
  } else {
    r.valid = true;
    r.failure = PlanFailure::None;
    r.message = "plan valid: " + std::to_string(steps.size()) +
                (steps.size() == 1 ? " step" : " steps") + ", goal reached";
  }
  finish_state();
  return r;
}

PlanValidation validate_plan(const Domain& domain, const Problem& problem,
                             const std::vector<PlanStep>& steps) {
  return PlanValidator(domain, problem).validate(steps);
}

PlanValidation validate_plan(const Domain& domain, const Problem& problem, const Plan& plan) {
  return PlanValidator(domain, problem).validate(plan.steps);
}

PlanValidation validate_plan_text(const Domain& domain, const Problem& problem,
                                  std::string_view sas_plan_text, const std::string& source_name) {
  return validate_plan(domain, problem, parse_sas_plan(sas_plan_text, source_name));
}

}  // namespace foon::pddl
