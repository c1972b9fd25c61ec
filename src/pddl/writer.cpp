// PDDL writer: deterministic text, one item per line, two-space indent.
//
// Layout (the golden strings in test/pddl/writer_test.cpp pin it down):
//   (define (domain NAME)
//     (:requirements :strips ...)
//     (:types
//       a b - parent
//     )
//     (:constants
//       x y - a
//     )
//     (:predicates
//       (p ?x - a)  ; comment
//     )
//     ; action comment
//     (:action NAME
//       :parameters (?x - a)
//       :precondition (and
//         (p ?x)
//       )
//       :effect (and
//         (q ?x)
//         (not (p ?x))
//       )
//     )
//   )
// Typed lists keep the order of the model and group consecutive names of the
// same type. :requirements lists :strips, the model's requirements in order,
// then whatever the model uses but does not declare (typing, negative-,
// disjunctive-, existential-preconditions, equality).
#include "foon/pddl/writer.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "foon/error.hpp"

namespace foon::pddl {
namespace {

// ---- typed lists -------------------------------------------------------------

/// Consecutive names with the same type: `a b - t`.
struct TypeGroup {
  std::vector<std::string> names;
  std::string type;
};

std::vector<TypeGroup> group_by_type(const std::vector<TypedName>& names) {
  std::vector<TypeGroup> groups;
  for (const TypedName& n : names) {
    if (groups.empty() || groups.back().type != n.type) groups.push_back({{}, n.type});
    groups.back().names.push_back(n.name);
  }
  return groups;
}

/// One group as text. An untyped group is written `- object` when the list is
/// typed or when more groups follow (otherwise the next type would absorb it).
std::string group_text(const TypeGroup& g, bool typed, bool last) {
  std::string out;
  for (std::size_t i = 0; i < g.names.size(); ++i) {
    if (i > 0) out += ' ';
    out += g.names[i];
  }
  if (!g.type.empty()) {
    out += " - " + g.type;
  } else if (typed || !last) {
    out += " - object";
  }
  return out;
}

/// The whole list on one line: `?a ?b - loc ?c - object`.
std::string typed_list_inline(const std::vector<TypedName>& names, bool typed) {
  std::vector<TypeGroup> groups = group_by_type(names);
  std::string out;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    if (i > 0) out += ' ';
    out += group_text(groups[i], typed, i + 1 == groups.size());
  }
  return out;
}

/// A section `(:KEYWORD` with one group per line, or `(:KEYWORD)` when empty.
void write_typed_section(std::string& out, const std::string& keyword,
                         const std::vector<TypedName>& names, bool typed) {
  if (names.empty()) {
    out += "  (:" + keyword + ")\n";
    return;
  }
  out += "  (:" + keyword + "\n";
  std::vector<TypeGroup> groups = group_by_type(names);
  for (std::size_t i = 0; i < groups.size(); ++i) {
    out += "    " + group_text(groups[i], typed, i + 1 == groups.size()) + "\n";
  }
  out += "  )\n";
}

bool any_typed(const std::vector<TypedName>& names) {
  return std::any_of(names.begin(), names.end(),
                     [](const TypedName& n) { return !n.type.empty(); });
}

bool condition_has_typed_variables(const Condition& c) {
  if (c.kind == Condition::Kind::Exists && any_typed(c.variables)) return true;
  return std::any_of(c.children.begin(), c.children.end(), condition_has_typed_variables);
}

bool domain_is_typed(const Domain& d) {
  if (!d.types.empty() || any_typed(d.constants)) return true;
  for (const PredicateSchema& p : d.predicates) {
    if (any_typed(p.parameters)) return true;
  }
  for (const Action& a : d.actions) {
    if (any_typed(a.parameters) || condition_has_typed_variables(a.precondition)) return true;
  }
  return false;
}

// ---- conditions --------------------------------------------------------------

void append_condition(std::string& out, const Condition& c, bool typed) {
  switch (c.kind) {
    case Condition::Kind::True:
      out += "(and)";
      return;
    case Condition::Kind::Atom:
      out += write_atom(c.atom);
      return;
    case Condition::Kind::Equals:
      out += "(=";
      for (const std::string& a : c.atom.args) out += " " + a;
      out += ")";
      return;
    case Condition::Kind::Not:
      out += "(not ";
      if (c.children.empty()) {
        out += "(and)";
      } else {
        append_condition(out, c.children.front(), typed);
      }
      out += ")";
      return;
    case Condition::Kind::And:
    case Condition::Kind::Or:
      out += c.kind == Condition::Kind::And ? "(and" : "(or";
      for (const Condition& child : c.children) {
        out += ' ';
        append_condition(out, child, typed);
      }
      out += ")";
      return;
    case Condition::Kind::Exists:
      out += "(exists (" + typed_list_inline(c.variables, typed) + ") ";
      if (c.children.empty()) {
        out += "(and)";
      } else {
        append_condition(out, c.children.front(), typed);
      }
      out += ")";
      return;
  }
}

std::string condition_text(const Condition& c, bool typed) {
  std::string out;
  append_condition(out, c, typed);
  return out;
}

/// A top-level condition: a non-empty conjunction gets one conjunct per line,
/// the closing parenthesis on its own line at `indent`.
std::string block_condition(const Condition& c, bool typed, const std::string& indent) {
  if (c.kind != Condition::Kind::And || c.children.empty()) return condition_text(c, typed);
  std::string out = "(and\n";
  for (const Condition& child : c.children) {
    out += indent + "  " + condition_text(child, typed) + "\n";
  }
  out += indent + ")";
  return out;
}

// ---- requirements ------------------------------------------------------------

struct UsedFeatures {
  bool negative = false;
  bool disjunctive = false;
  bool existential = false;
  bool equality = false;
};

void collect_features(const Condition& c, UsedFeatures& f) {
  switch (c.kind) {
    case Condition::Kind::True:
    case Condition::Kind::Atom:
      break;
    case Condition::Kind::Equals:
      f.equality = true;
      break;
    case Condition::Kind::Not:
      if (!c.children.empty()) {
        const Condition::Kind k = c.children.front().kind;
        if (k == Condition::Kind::Atom) f.negative = true;
        if (k != Condition::Kind::Atom && k != Condition::Kind::Equals) f.disjunctive = true;
      }
      break;
    case Condition::Kind::And:
      break;
    case Condition::Kind::Or:
      f.disjunctive = true;
      break;
    case Condition::Kind::Exists:
      f.existential = true;
      break;
  }
  for (const Condition& child : c.children) collect_features(child, f);
}

std::vector<std::string> requirements_of(const Domain& d, bool typed) {
  std::vector<std::string> reqs{"strips"};
  auto add = [&reqs](std::string r) {
    if (!r.empty() && r.front() == ':') r.erase(0, 1);
    if (!r.empty() && std::find(reqs.begin(), reqs.end(), r) == reqs.end()) reqs.push_back(r);
  };
  for (const std::string& r : d.requirements) add(r);
  UsedFeatures f;
  for (const Action& a : d.actions) collect_features(a.precondition, f);
  if (typed) add("typing");
  if (f.negative) add("negative-preconditions");
  if (f.disjunctive) add("disjunctive-preconditions");
  if (f.existential) add("existential-preconditions");
  if (f.equality) add("equality");
  return reqs;
}

/// Comment text as a single line (newlines become spaces).
std::string one_line(const std::string& text) {
  std::string out = text;
  for (char& ch : out) {
    if (ch == '\n' || ch == '\r') ch = ' ';
  }
  return out;
}

void write_action(std::string& out, const Action& a, bool typed) {
  if (!a.comment.empty()) {
    std::size_t start = 0;
    while (start <= a.comment.size()) {
      std::size_t end = a.comment.find('\n', start);
      if (end == std::string::npos) end = a.comment.size();
      std::string line = a.comment.substr(start, end - start);
      if (!line.empty() && line.back() == '\r') line.pop_back();
      out += line.empty() ? "  ;\n" : "  ; " + line + "\n";
      start = end + 1;
    }
  }
  out += "  (:action " + a.name + "\n";
  out += "    :parameters (" + typed_list_inline(a.parameters, typed) + ")\n";
  out += "    :precondition " + block_condition(a.precondition, typed, "    ") + "\n";
  if (a.add.empty() && a.del.empty()) {
    out += "    :effect (and)\n";
  } else {
    out += "    :effect (and\n";
    for (const Atom& atom : a.add) out += "      " + write_atom(atom) + "\n";
    for (const Atom& atom : a.del) out += "      (not " + write_atom(atom) + ")\n";
    out += "    )\n";
  }
  out += "  )\n";
}

std::string errno_text(int err) { return std::strerror(err); }

/// The permission bits a newly created file would get (0666 & ~umask).
mode_t new_file_mode() {
  // umask() cannot be read without changing it (not thread-safe); Linux shows it here.
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    if (line.rfind("Umask:", 0) == 0) {
      try {
        return static_cast<mode_t>(0666 & ~std::stoul(line.substr(6), nullptr, 8));
      } catch (const std::exception&) {
        break;
      }
    }
  }
  return 0644;
}

}  // namespace

std::string write_atom(const Atom& atom) {
  std::string out = "(" + atom.predicate;
  for (const std::string& a : atom.args) out += " " + a;
  return out + ")";
}

std::string write_condition(const Condition& condition) {
  return condition_text(condition, condition_has_typed_variables(condition));
}

std::string write_domain(const Domain& domain) {
  const bool typed = domain_is_typed(domain);
  std::string out = "(define (domain " + domain.name + ")\n";

  out += "  (:requirements";
  for (const std::string& r : requirements_of(domain, typed)) out += " :" + r;
  out += ")\n";

  std::vector<TypedName> types;
  for (const TypedName& t : domain.types) {
    if (t.name != "object") types.push_back(t);
  }
  if (!types.empty()) write_typed_section(out, "types", types, true);
  if (!domain.constants.empty()) write_typed_section(out, "constants", domain.constants, typed);

  if (domain.predicates.empty()) {
    out += "  (:predicates)\n";
  } else {
    out += "  (:predicates\n";
    for (const PredicateSchema& p : domain.predicates) {
      out += "    (" + p.name;
      if (!p.parameters.empty()) out += " " + typed_list_inline(p.parameters, typed);
      out += ")";
      if (!p.comment.empty()) out += "  ; " + one_line(p.comment);
      out += "\n";
    }
    out += "  )\n";
  }

  for (const Action& a : domain.actions) write_action(out, a, typed);
  out += ")\n";
  return out;
}

std::string write_problem(const Problem& problem) {
  const bool typed = any_typed(problem.objects);
  std::string out = "(define (problem " + problem.name + ")\n";
  out += "  (:domain " + problem.domain_name + ")\n";
  write_typed_section(out, "objects", problem.objects, typed);
  if (problem.init.empty()) {
    out += "  (:init)\n";
  } else {
    out += "  (:init\n";
    for (const Atom& a : problem.init) out += "    " + write_atom(a) + "\n";
    out += "  )\n";
  }
  out += "  (:goal " +
         block_condition(problem.goal, condition_has_typed_variables(problem.goal), "  ") + ")\n";
  out += ")\n";
  return out;
}

void write_text_file_atomically(const std::filesystem::path& path, const std::string& text) {
  namespace fs = std::filesystem;
  if (path.filename().empty()) {
    throw IoError("cannot write '" + path.string() + "': not a file name");
  }
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::string tmpl = (dir / ("." + path.filename().string() + ".tmp-XXXXXX")).string();
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back('\0');

  const int fd = ::mkostemp(buf.data(), O_CLOEXEC);
  if (fd < 0) {
    const int err = errno;
    throw IoError("cannot write '" + path.string() + "': cannot create a temporary file in '" +
                  dir.string() + "': " + errno_text(err));
  }
  const std::string tmp(buf.data());
  auto fail = [&](const std::string& what, int err, bool close_fd) {
    if (close_fd) ::close(fd);
    ::unlink(tmp.c_str());
    throw IoError("cannot write '" + path.string() + "': " + what + ": " + errno_text(err));
  };

  // Keep the mode of the file being replaced, else what a new file would get.
  struct stat st {};
  const mode_t mode =
      ::stat(path.c_str(), &st) == 0 ? static_cast<mode_t>(st.st_mode & 07777) : new_file_mode();
  if (::fchmod(fd, mode) != 0) fail("fchmod", errno, true);

  const char* data = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, data, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("write", errno, true);
    }
    data += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 && errno != EINVAL && errno != EROFS) fail("fsync", errno, true);
  if (::close(fd) != 0) fail("close", errno, false);
  if (::rename(tmp.c_str(), path.c_str()) != 0) fail("rename", errno, false);
}

}  // namespace foon::pddl
