// MotionVocabulary: the motions file read with yaml-cpp, and name matching.
#include "foon/planning/motion_vocabulary.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>

#include <yaml-cpp/yaml.h>

#include "foon/error.hpp"

namespace foon {
namespace {

constexpr const char* kGoalKinds = "placement, transfer, insertion, mixing, cutting";

bool is_separator(char c) { return c == ' ' || c == '_' || c == '-' || c == '\t'; }

/// A node's place in the file (1-based; yaml-cpp counts from 0).
std::size_t line_of(const YAML::Node& node) {
  return static_cast<std::size_t>(node.Mark().line + 1);
}
std::size_t column_of(const YAML::Node& node) {
  return static_cast<std::size_t>(node.Mark().column + 1);
}

[[noreturn]] void fail(const std::string& source, const YAML::Node& at, const std::string& why) {
  throw ParseError(source, line_of(at), column_of(at), why);
}

/// A non-empty scalar.
std::string scalar(const std::string& source, const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar()) fail(source, node, key + ": expected a name");
  const std::string value = node.Scalar();
  if (value.empty()) fail(source, node, key + ": empty name");
  return value;
}

/// A non-empty list of non-empty scalars.
std::vector<std::string> scalar_list(const std::string& source, const YAML::Node& node,
                                     const std::string& key) {
  if (!node.IsSequence()) fail(source, node, key + ": expected a list [a, b, ...]");
  if (node.size() == 0) fail(source, node, key + ": the list is empty");
  std::vector<std::string> out;
  for (const YAML::Node& item : node) {
    if (item.IsNull()) fail(source, node, key + ": empty name");
    out.push_back(scalar(source, item, key));
  }
  return out;
}

bool is_pattern(const std::string& normalized) {
  return !normalized.empty() && normalized.back() == '*';
}

}  // namespace

const char* to_string(MicroGoalKind kind) {
  switch (kind) {
    case MicroGoalKind::Placement:
      return "placement";
    case MicroGoalKind::Transfer:
      return "transfer";
    case MicroGoalKind::Insertion:
      return "insertion";
    case MicroGoalKind::Mixing:
      return "mixing";
    case MicroGoalKind::Cutting:
      return "cutting";
  }
  return "placement";
}

std::optional<MicroGoalKind> micro_goal_kind_from_string(const std::string& name) {
  for (MicroGoalKind kind :
       {MicroGoalKind::Placement, MicroGoalKind::Transfer, MicroGoalKind::Insertion,
        MicroGoalKind::Mixing, MicroGoalKind::Cutting})
    if (name == to_string(kind)) return kind;
  return std::nullopt;
}

std::string normalized_motion_name(const std::string& name) {
  std::string out;
  bool separator = false;
  for (char c : name) {
    if (is_separator(c)) {
      separator = true;
      continue;
    }
    if (separator && !out.empty()) out += '-';
    separator = false;
    out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

MotionVocabulary MotionVocabulary::load(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot read the motion vocabulary " + path.string());
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw IoError("cannot read the motion vocabulary " + path.string());
  return parse(text.str(), path.string());
}

MotionVocabulary MotionVocabulary::parse(const std::string& text, const std::string& source_name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ParseError(source_name, static_cast<std::size_t>(e.mark.line + 1),
                     static_cast<std::size_t>(e.mark.column + 1), e.msg);
  }
  if (!root || root.IsNull())
    throw ParseError(source_name, 0, 0, "empty: expected 'motions:' and entries");
  if (!root.IsMap()) fail(source_name, root, "expected 'motions:' and entries");
  for (const auto& key_value : root)
    if (key_value.first.Scalar() != "motions")
      fail(source_name, key_value.first,
           "unknown key '" + key_value.first.Scalar() + "' (expected motions)");
  const YAML::Node motions = root["motions"];
  if (!motions || motions.IsNull()) throw ParseError(source_name, 0, 0, "no motion entries");
  if (!motions.IsSequence())
    fail(source_name, motions, "motions: expected a list of entries '- names: [...]'");
  MotionVocabulary vocabulary;
  vocabulary.source_ = source_name;
  std::map<std::string, std::size_t> first_line;  // normalized name -> its line
  for (const YAML::Node& node : motions) {
    if (!node.IsMap()) fail(source_name, node, "an entry is a mapping of names, skills and goal");
    Entry entry;
    entry.line = line_of(node);
    std::map<std::string, bool> seen;  // yaml-cpp keeps a key given twice: refused here
    for (const auto& key_value : node) {
      const std::string key = key_value.first.Scalar();
      if (key != "names" && key != "skills" && key != "goal")
        fail(source_name, key_value.first,
             "unknown key '" + key + "' (expected names, skills, goal)");
      if (seen[key])
        fail(source_name, key_value.first, "'" + key + "' is given twice in this entry");
      seen[key] = true;
    }
    for (const char* key : {"names", "skills", "goal"})
      if (!node[key]) fail(source_name, node, std::string("the entry lacks '") + key + "'");
    entry.names = scalar_list(source_name, node["names"], "names");
    for (const std::string& name : entry.names) {
      const std::string normalized = normalized_motion_name(name);
      if (normalized.empty() || normalized == "*")
        fail(source_name, node["names"], "names: '" + name + "' names no motion");
      const auto [it, inserted] = first_line.emplace(normalized, line_of(node["names"]));
      if (!inserted)
        fail(source_name, node["names"],
             "names: '" + name + "' is already given on line " + std::to_string(it->second));
    }
    entry.skills = scalar_list(source_name, node["skills"], "skills");
    const std::string kind = scalar(source_name, node["goal"], "goal");
    const std::optional<MicroGoalKind> goal = micro_goal_kind_from_string(kind);
    if (!goal)
      fail(source_name, node["goal"],
           "goal: unknown kind '" + kind + "' (expected one of " + kGoalKinds + ")");
    entry.goal = *goal;
    vocabulary.entries_.push_back(std::move(entry));
  }
  if (vocabulary.entries_.empty()) throw ParseError(source_name, 0, 0, "no motion entries");
  return vocabulary;
}

std::optional<MotionVocabularyEntry> MotionVocabulary::find(const std::string& motion_name) const {
  const std::string wanted = normalized_motion_name(motion_name);
  if (wanted.empty()) return std::nullopt;
  const Entry* best = nullptr;
  std::string best_name;
  std::size_t best_prefix = 0;
  for (const Entry& entry : entries_) {
    for (const std::string& name : entry.names) {
      const std::string normalized = normalized_motion_name(name);
      if (normalized == wanted)
        return MotionVocabularyEntry{name, entry.skills, entry.goal, entry.line};
      if (!is_pattern(normalized)) continue;
      const std::string prefix = normalized.substr(0, normalized.size() - 1);
      if (wanted.compare(0, prefix.size(), prefix) == 0 && (!best || prefix.size() > best_prefix)) {
        best = &entry;
        best_name = name;
        best_prefix = prefix.size();
      }
    }
  }
  if (!best) return std::nullopt;
  return MotionVocabularyEntry{best_name, best->skills, best->goal, best->line};
}

std::vector<std::string> MotionVocabulary::supported_names() const {
  std::vector<std::string> out;
  for (const Entry& entry : entries_) out.insert(out.end(), entry.names.begin(), entry.names.end());
  return out;
}

void MotionVocabulary::check_skills(const pddl::Domain& micro_domain) const {
  for (const Entry& entry : entries_)
    for (const std::string& skill : entry.skills) {
      const bool known =
          std::any_of(micro_domain.actions.begin(), micro_domain.actions.end(),
                      [&](const pddl::Action& action) { return action.name == skill; });
      if (!known)
        throw InputError(ParseError::format(source_, entry.line, 0,
                                            "skill '" + skill + "' is not an action of the " +
                                                "micro domain '" + micro_domain.name + "'"));
    }
}

}  // namespace foon
