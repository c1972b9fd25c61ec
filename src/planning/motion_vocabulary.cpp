// MotionVocabulary: the motions file read line by line, and name matching.
#include "foon/planning/motion_vocabulary.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>

#include "foon/error.hpp"

namespace foon {
namespace {

constexpr const char* kGoalKinds = "placement, transfer, insertion, mixing, cutting";

bool is_separator(char c) { return c == ' ' || c == '_' || c == '-' || c == '\t'; }

/// The line without its comment ('#' outside quotes) and trailing blanks.
std::string without_comment(const std::string& line) {
  std::string out;
  char quote = 0;
  for (char c : line) {
    if (quote) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#') {
      break;
    }
    out += c;
  }
  while (!out.empty() && std::isspace(static_cast<unsigned char>(out.back()))) out.pop_back();
  return out;
}

std::string trimmed(const std::string& text) {
  std::size_t begin = 0, end = text.size();
  while (begin < end && std::isspace(static_cast<unsigned char>(text[begin]))) ++begin;
  while (end > begin && std::isspace(static_cast<unsigned char>(text[end - 1]))) --end;
  return text.substr(begin, end - begin);
}

/// Reads one line of the file, with its number, for the messages.
class LineReader {
 public:
  LineReader(std::string source, std::size_t line) : source_(std::move(source)), line_(line) {}
  [[noreturn]] void fail(const std::string& why) const { throw ParseError(source_, line_, 0, why); }

  /// A scalar, unquoted when quoted; an empty one is an error naming `what`.
  std::string scalar(const std::string& text, const std::string& what) const {
    std::string value = trimmed(text);
    if (value.size() >= 2 && (value.front() == '"' || value.front() == '\'')) {
      if (value.back() != value.front()) fail(what + ": unterminated quote in " + value);
      value = value.substr(1, value.size() - 2);
    } else if (!value.empty() && (value.front() == '"' || value.front() == '\'')) {
      fail(what + ": unterminated quote in " + value);
    }
    if (value.empty()) fail(what + ": empty name");
    return value;
  }

  /// A flow list "[a, b, "c d"]" with at least one element.
  std::vector<std::string> list(const std::string& text, const std::string& key) const {
    const std::string value = trimmed(text);
    if (value.size() < 2 || value.front() != '[' || value.back() != ']')
      fail(key + ": expected a list [a, b, ...], found '" + value + "'");
    std::vector<std::string> items;
    std::string item;
    char quote = 0;
    for (std::size_t i = 1; i + 1 < value.size(); ++i) {
      const char c = value[i];
      if (quote && c == quote)
        quote = 0;
      else if (!quote && (c == '"' || c == '\''))
        quote = c;
      if (!quote && c == ',') {
        items.push_back(scalar(item, key));
        item.clear();
      } else {
        item += c;
      }
    }
    if (quote) fail(key + ": unterminated quote");
    if (!trimmed(item).empty() || !items.empty()) items.push_back(scalar(item, key));
    if (items.empty()) fail(key + ": the list is empty");
    return items;
  }

 private:
  std::string source_;
  std::size_t line_;
};

/// "key: value" split at the first ':' outside quotes; the key trimmed.
bool split_key(const std::string& text, std::string& key, std::string& value) {
  char quote = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quote && c == quote)
      quote = 0;
    else if (!quote && (c == '"' || c == '\''))
      quote = c;
    else if (!quote && c == ':') {
      key = trimmed(text.substr(0, i));
      value = text.substr(i + 1);
      return true;
    }
  }
  return false;
}

/// '[' minus ']' outside quotes.
int open_brackets(const std::string& text) {
  int depth = 0;
  char quote = 0;
  for (char c : text) {
    if (quote && c == quote)
      quote = 0;
    else if (!quote && (c == '"' || c == '\''))
      quote = c;
    else if (!quote && c == '[')
      ++depth;
    else if (!quote && c == ']')
      --depth;
  }
  return depth;
}

/// A line of the file as the parser reads it: comments gone, a flow list
/// continued over several lines joined into its first line.
struct LogicalLine {
  std::size_t number = 0;  ///< of its first physical line
  std::string text;
};

std::vector<LogicalLine> logical_lines(const std::string& text) {
  std::vector<LogicalLine> out;
  std::istringstream lines(text);
  std::string raw;
  std::size_t number = 0;
  int depth = 0;
  while (std::getline(lines, raw)) {
    ++number;
    if (!raw.empty() && raw.back() == '\r') raw.pop_back();
    const std::string line = without_comment(raw);
    if (trimmed(line).empty()) continue;
    if (depth > 0) {
      out.back().text += " " + trimmed(line);
    } else {
      out.push_back({number, line});
    }
    depth += open_brackets(line);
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
  MotionVocabulary vocabulary;
  vocabulary.source_ = source_name;
  bool header = false;
  std::optional<Entry> entry;
  std::map<std::string, std::size_t> first_line;  // normalized name -> its line
  std::map<std::string, bool> keys_seen;
  const auto finish_entry = [&](std::size_t at) {
    if (!entry) return;
    const LineReader reader(source_name, entry->line);
    for (const char* key : {"names", "skills", "goal"})
      if (!keys_seen[key])
        reader.fail(std::string("the entry lacks '") + key + "'" +
                    (at ? " (it ends before line " + std::to_string(at) + ")" : ""));
    vocabulary.entries_.push_back(std::move(*entry));
    entry.reset();
  };
  for (const LogicalLine& logical : logical_lines(text)) {
    const std::size_t number = logical.number;
    const std::string& line = logical.text;
    const LineReader reader(source_name, number);
    if (line.find('\t') != std::string::npos)
      reader.fail("tabs are not allowed; indent with spaces");
    const std::size_t indent = line.find_first_not_of(' ');
    std::string body = line.substr(indent);
    if (!header) {
      if (indent != 0 || body != "motions:")
        reader.fail("expected 'motions:' first, found '" + trimmed(line) + "'");
      header = true;
      continue;
    }
    if (indent == 2 && body.rfind("- ", 0) == 0) {
      finish_entry(number);
      entry = Entry{};
      entry->line = number;
      keys_seen.clear();
      body = body.substr(2);
    } else if (indent == 4 && entry) {
      // another key of the entry
    } else {
      reader.fail("expected an entry '  - names: [...]' or one of its keys indented by 4 spaces");
    }
    std::string key, value;
    if (!split_key(body, key, value)) reader.fail("expected 'key: value', found '" + body + "'");
    if (key != "names" && key != "skills" && key != "goal")
      reader.fail("unknown key '" + key + "' (expected names, skills, goal)");
    if (keys_seen[key]) reader.fail("'" + key + "' is given twice in this entry");
    keys_seen[key] = true;
    if (key == "names") {
      entry->names = reader.list(value, key);
      for (const std::string& name : entry->names) {
        const std::string normalized = normalized_motion_name(name);
        if (normalized.empty() || normalized == "*")
          reader.fail("names: '" + name + "' names no motion");
        const auto [it, inserted] = first_line.emplace(normalized, number);
        if (!inserted)
          reader.fail("names: '" + name + "' is already given on line " +
                      std::to_string(it->second));
      }
    } else if (key == "skills") {
      entry->skills = reader.list(value, key);
    } else {
      const std::string kind = reader.scalar(value, key);
      const std::optional<MicroGoalKind> goal = micro_goal_kind_from_string(kind);
      if (!goal)
        reader.fail("goal: unknown kind '" + kind + "' (expected one of " + kGoalKinds + ")");
      entry->goal = *goal;
    }
  }
  if (!header) throw ParseError(source_name, 0, 0, "empty: expected 'motions:' and entries");
  finish_entry(0);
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
