// SAS writer. Layout of output.sas (version 3), as Fast Downward's translator
// writes it and the search's task reader expects it:
//   begin_version 3 end_version
//   begin_metric 0 end_metric                     (0: unit costs, written as 1)
//   N, then N x: begin_variable NAME AXIOM_LAYER(-1) RANGE VALUE_NAME... end_variable
//   M mutex groups (0 here)
//   begin_state VALUE... end_state                  (one value per variable)
//   begin_goal K (VAR VALUE)... end_goal
//   O, then O x: begin_operator NAME
//                P (VAR VALUE)...                   prevail conditions
//                E (C [CVAR CVALUE]... VAR PRE POST)... effects (C = 0: none conditional)
//                COST end_operator
//   A axioms (0 here)
#include "foon/pddl/sas_writer.hpp"

#include <algorithm>
#include <charconv>
#include <map>
#include <utility>
#include <vector>

#include "foon/error.hpp"

namespace foon::pddl {
namespace {

std::string value_name(const Atom& a) {
  std::string out = a.predicate + "(";
  for (std::size_t i = 0; i < a.args.size(); ++i) {
    if (i > 0) out += ", ";
    out += a.args[i];
  }
  return out + ")";
}

/// Throws unless every id names an atom; `where` is only called on error.
template <typename Where>
void check_ids(const GroundTask& task, const std::vector<AtomId>& ids, const Where& where) {
  for (AtomId id : ids) {
    if (id >= task.atoms.size()) {
      throw Error("write_sas: " + where() + " refers to atom " + std::to_string(id) +
                  " but the task has " + std::to_string(task.atoms.size()) + " atoms");
    }
  }
}

void append_int(std::string& out, long long v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

enum class Conflict { Error, ZeroWins };

/// (atom, value) sorted by atom: value 0 for `zero`, 1 for `one`; an atom in
/// both is an error or gets 0.
std::vector<std::pair<AtomId, int>> values_of(const std::vector<AtomId>& zero,
                                              const std::vector<AtomId>& one, Conflict conflict,
                                              const GroundTask& task, const GroundAction& a) {
  std::vector<std::pair<AtomId, int>> all;
  all.reserve(zero.size() + one.size());
  for (AtomId id : zero) all.emplace_back(id, 0);
  for (AtomId id : one) all.emplace_back(id, 1);
  std::sort(all.begin(), all.end());  // for one atom, value 0 comes first
  std::vector<std::pair<AtomId, int>> out;
  out.reserve(all.size());
  for (const auto& e : all) {
    if (!out.empty() && out.back().first == e.first) {
      if (out.back().second != e.second && conflict == Conflict::Error) {
        throw Error("write_sas: action " + a.text() + " requires " + task.atom_text(e.first) +
                    " both true and false");
      }
      continue;  // the same value again, or 1 after 0 (0 wins)
    }
    out.push_back(e);
  }
  return out;
}

}  // namespace

std::string sas_operator_name(const GroundAction& action) {
  std::string out = action.name;
  for (const std::string& a : action.args) out += " " + a;
  return out;
}

std::string write_sas(const GroundTask& task) {
  const std::size_t n = task.atoms.size();
  check_ids(task, task.init, [] { return std::string("the initial state"); });
  check_ids(task, task.goal, [] { return std::string("the goal"); });
  check_ids(task, task.goal_negative, [] { return std::string("the goal"); });
  for (const GroundAction& a : task.actions) {
    for (const auto* ids : {&a.pre, &a.pre_negative, &a.add, &a.del}) {
      check_ids(task, *ids, [&] { return "action " + a.text(); });
    }
  }
  const bool extra = !task.solvable;  // the unreachable-goal variable
  const std::size_t vars = n + (extra ? 1 : 0);

  std::string out;
  out.reserve(128 + n * 64 + task.actions.size() * 96);
  out += "begin_version\n3\nend_version\nbegin_metric\n0\nend_metric\n";
  append_int(out, static_cast<long long>(vars));
  out += '\n';
  for (std::size_t v = 0; v < n; ++v) {
    const std::string name = value_name(task.atoms[v]);
    out += "begin_variable\nvar";
    append_int(out, static_cast<long long>(v));
    out += "\n-1\n2\nAtom " + name + "\nNegatedAtom " + name + "\nend_variable\n";
  }
  if (extra) {
    out += "begin_variable\nvar";
    append_int(out, static_cast<long long>(n));
    out += "\n-1\n2\nAtom @unreachable-goal()\nNegatedAtom @unreachable-goal()\nend_variable\n";
  }
  out += "0\n";  // mutex groups

  std::vector<char> init(vars, 0);
  for (AtomId id : task.init) init[id] = 1;
  out += "begin_state\n";
  for (std::size_t v = 0; v < vars; ++v) out += init[v] ? "0\n" : "1\n";
  out += "end_state\n";

  std::map<std::size_t, int> goal;
  for (AtomId id : task.goal) goal[id] = 0;
  for (AtomId id : task.goal_negative) {
    const auto [it, fresh] = goal.emplace(id, 1);
    if (!fresh && it->second != 1) {
      throw Error("write_sas: the goal requires " + task.atom_text(id) + " both true and false");
    }
  }
  if (extra) goal[n] = 0;
  out += "begin_goal\n";
  append_int(out, static_cast<long long>(goal.size()));
  out += '\n';
  for (const auto& [var, val] : goal) {
    append_int(out, static_cast<long long>(var));
    out += ' ';
    append_int(out, val);
    out += '\n';
  }
  out += "end_goal\n";

  append_int(out, static_cast<long long>(task.actions.size()));
  out += '\n';
  std::vector<std::pair<AtomId, int>> prevail;
  std::vector<std::pair<AtomId, std::pair<int, int>>> effects;
  for (const GroundAction& a : task.actions) {
    // value each precondition needs; value after the operator (delete-then-add: add wins)
    const auto required = values_of(a.pre, a.pre_negative, Conflict::Error, task, a);
    const auto after = values_of(a.add, a.del, Conflict::ZeroWins, task, a);
    prevail.clear();
    effects.clear();
    std::size_t j = 0;
    for (const auto& [id, val] : required) {
      while (j < after.size() && after[j].first < id) ++j;
      if (j == after.size() || after[j].first != id || after[j].second == val)
        prevail.emplace_back(id, val);
    }
    std::size_t k = 0;
    for (const auto& [id, val] : after) {
      while (k < required.size() && required[k].first < id) ++k;
      const bool has_pre = k < required.size() && required[k].first == id;
      if (has_pre && required[k].second == val) continue;  // no change: a prevail condition
      effects.push_back({id, {has_pre ? required[k].second : -1, val}});
    }
    out += "begin_operator\n";
    out += sas_operator_name(a);
    out += '\n';
    append_int(out, static_cast<long long>(prevail.size()));
    out += '\n';
    for (const auto& [id, val] : prevail) {
      append_int(out, id);
      out += ' ';
      append_int(out, val);
      out += '\n';
    }
    append_int(out, static_cast<long long>(effects.size()));
    out += '\n';
    for (const auto& [id, pp] : effects) {
      out += "0 ";
      append_int(out, id);
      out += ' ';
      append_int(out, pp.first);
      out += ' ';
      append_int(out, pp.second);
      out += '\n';
    }
    out += "1\nend_operator\n";
  }
  out += "0\n";  // axioms
  return out;
}

void write_sas(std::ostream& out, const GroundTask& task) { out << write_sas(task); }

}  // namespace foon::pddl
