// Reader for the FOON text format (see foon/graph/foon_reader.hpp).
//
// The parser works line by line on a string_view and never recurses, so any
// byte sequence either yields a graph or a foon::ParseError naming
// FILE:LINE:COLUMN (1-based, columns in bytes) and what was expected.
//
// Decisions beyond the header:
//  * Blank lines, trailing spaces/tabs/CR, a UTF-8 BOM, a leading `//` and empty
//    units (`//` right after `//`) are tolerated; a final unit may lack its `//`.
//  * Fields are separated by tabs and trimmed of spaces; empty optional columns
//    are ignored.
//  * O line columns after the motion identifier: `!` (goal) and at most one
//    other value (kept as UnitObject::annotation), in either order.
//  * S line: at most one qualifier column, `[relative]` or `{a,b}`; ingredient
//    names are trimmed (`{jelly, peanut butter}` == `{jelly,peanut butter}`) and
//    empty names are ignored (the dataset writes `{salt,garlic powder,}`), so `{}`
//    and `{,}` are an empty set; `[]` is an empty relative object.
//  * A unit needs at least one input and at least one output object and exactly
//    one M line; with ReadOptions::skip_invalid_units such a unit is left out.
//  * ReadOptions::normalize_lines: LineParser::irregular() is where the strict
//    reader throws and the lenient one reads on; every other ParseError of an
//    O/S/M line is caught by the line loop and leaves the unit out. Lines of a
//    unit being left out are not parsed (one warning per unit). A line's first
//    character is checked outside that catch, so text that is no FOON still throws.
#include "foon/graph/foon_reader.hpp"

#include <fstream>
#include <optional>
#include <sstream>
#include <system_error>
#include <utility>

#include "foon/error.hpp"
#include "foon/printable.hpp"

namespace foon {
namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
  return s;
}

/// Human-readable quote of (the start of) some text up to a tab: 'abc' (through
/// foon::printable: \r, \x00, ...), tab, end of line.
std::string quote(std::string_view text, std::size_t max_bytes = 24) {
  if (text.empty()) return "end of line";
  if (text.front() == '\t') return "tab";
  return "'" + printable(text.substr(0, text.find('\t')), max_bytes) + "'";
}

/// One character, for "found X" of a line start.
std::string quote_char(std::string_view text) {
  if (text.empty()) return "end of line";
  if (text.front() == '\t') return "tab";
  if (text.front() == ' ') return "' '";
  return quote(text.substr(0, 1));
}

/// A tab-separated column: its text (untrimmed) and 1-based column of its start.
struct Field {
  std::string_view text;
  std::size_t column = 0;
};

class LineParser {
 public:
  /// `normalized` null: strict, irregular() throws. `column_offset`: bytes
  /// removed before `line` (leading blanks), added to every column reported.
  LineParser(const std::string& source, std::size_t line_number, std::string_view line,
             std::vector<ParseError>* normalized = nullptr, std::size_t column_offset = 0)
      : source_(source),
        number_(line_number),
        line_(line),
        normalized_(normalized),
        column_offset_(column_offset) {}

  [[noreturn]] void fail(std::size_t column, const std::string& message) const {
    throw ParseError(source_, number_, column + column_offset_, message);
  }

  /// An irregularity whose meaning is clear: strict, fail(column, message);
  /// lenient, a warning "MESSAGE; read as READING" and the caller reads on.
  void irregular(std::size_t column, const std::string& message, const std::string& reading) const {
    if (normalized_ == nullptr) fail(column, message);
    normalized_->emplace_back(source_, number_, column + column_offset_,
                              message + "; read as " + reading);
  }

  bool normalizing() const { return normalized_ != nullptr; }

  /// Digits after the line letter (position 1), followed by a tab and `next`.
  /// Returns the id; `fields` gets the tab-separated columns after it.
  std::string id_and_fields(const char* what, const char* next, std::vector<Field>& fields) const {
    std::size_t p = 1;
    while (p < line_.size() && is_digit(line_[p])) ++p;
    if (p == 1)
      fail(2, std::string("expected digits of the ") + what + " id after '" + line_[0] +
                  "' but found " + quote_char(line_.substr(1)));
    std::size_t tab = p;
    while (normalizing() && tab < line_.size() && line_[tab] == ' ') ++tab;
    const std::string message = std::string("expected tab and ") + next + " after the " + what +
                                " id but found " + quote_char(line_.substr(p));
    if (tab == line_.size() || line_[tab] != '\t') fail(p + 1, message);
    if (tab != p) irregular(p + 1, message, "the id without the spaces");
    const std::string id(line_.substr(1, p - 1));
    split_fields(tab + 1, fields);
    return id;
  }

  std::size_t end_column() const { return line_.size() + 1; }
  std::size_t number() const { return number_; }

 private:
  void split_fields(std::size_t start, std::vector<Field>& fields) const {
    fields.clear();
    std::size_t p = start;
    while (true) {
      const std::size_t tab = line_.find('\t', p);
      const std::size_t end = tab == std::string_view::npos ? line_.size() : tab;
      fields.push_back(Field{line_.substr(p, end - p), p + 1});
      if (tab == std::string_view::npos) break;
      p = tab + 1;
    }
  }

  const std::string& source_;
  std::size_t number_;
  std::string_view line_;
  std::vector<ParseError>* normalized_;
  std::size_t column_offset_;
};

/// What a required field holds when it is empty, for "found ...".
std::string describe_empty(const std::vector<Field>& fields, std::size_t index) {
  const Field& f = fields[index];
  if (!f.text.empty()) return "blank field";
  return index + 1 < fields.size() ? "tab" : "end of line";
}

/// What an irregular motion identifier means: digits worth 0 or 1 (`00`, `01`),
/// either followed by a goal mark (`1!`, `0 !`), or a goal mark alone (`!`: '0').
struct MotionIdentifierReading {
  bool in_motion = false;
  bool goal = false;
  std::string reading;  ///< "'1' and the goal mark '!'"
};

std::optional<MotionIdentifierReading> normalize_motion_identifier(std::string_view flag) {
  MotionIdentifierReading result;
  while (!flag.empty() && flag.back() == '!') {
    result.goal = true;
    flag = trim(flag.substr(0, flag.size() - 1));
  }
  if (!flag.empty()) {
    for (char c : flag)
      if (!is_digit(c)) return std::nullopt;
    const std::size_t first = flag.find_first_not_of('0');
    if (first != std::string_view::npos && flag.substr(first) != "1") return std::nullopt;
    result.in_motion = first != std::string_view::npos;
  }
  result.reading = result.in_motion ? "'1'" : "'0'";
  if (result.goal) result.reading += " and the goal mark '!'";
  return result;
}

struct ParsedObject {
  ObjectNode node;
  bool in_motion = false;
  std::string annotation;
  std::size_t line = 0;  ///< the 'O' line
};

ParsedObject parse_object_line(const LineParser& lp) {
  std::vector<Field> fields;
  ParsedObject result;
  result.line = lp.number();
  result.node.type_id = lp.id_and_fields("object", "object type", fields);
  const std::string_view type = trim(fields[0].text);
  if (type.empty())
    lp.fail(fields[0].column, "expected object type but found " + describe_empty(fields, 0));
  result.node.type = std::string(type);
  if (fields.size() < 2) {
    lp.irregular(lp.end_column(),
                 "expected tab and motion identifier '0' or '1' but found end of line", "'0'");
    return result;
  }
  std::size_t f = 1;  // the column of the motion identifier
  if (lp.normalizing() && trim(fields[1].text).empty()) {
    std::size_t next = 2;
    while (next < fields.size() && trim(fields[next].text).empty()) ++next;
    const std::string message =
        "expected motion identifier '0' or '1' but found " + describe_empty(fields, 1);
    if (next == fields.size()) {
      lp.irregular(fields[1].column, message, "'0'");
      return result;
    }
    lp.irregular(fields[1].column, message,
                 "the next column (" + quote(trim(fields[next].text)) + ")");
    f = next;
  }
  const std::string_view flag = trim(fields[f].text);
  const std::string flag_message = "expected motion identifier '0' or '1' but found " +
                                   (flag.empty() ? describe_empty(fields, f) : quote(flag));
  if (flag == "0" || flag == "1") {
    result.in_motion = flag == "1";
  } else if (const auto normal = normalize_motion_identifier(flag); normal && lp.normalizing()) {
    lp.irregular(fields[f].column, flag_message, normal->reading);
    result.in_motion = normal->in_motion;
    result.node.is_goal = result.node.is_goal || normal->goal;
  } else {
    lp.fail(fields[f].column, flag_message);
  }
  for (std::size_t i = f + 1; i < fields.size(); ++i) {
    const std::string_view extra = trim(fields[i].text);
    if (extra.empty()) continue;
    if (extra == "!") {
      result.node.is_goal = true;
    } else if (result.annotation.empty()) {
      result.annotation = std::string(extra);
    } else {
      lp.irregular(fields[i].column,
                   "expected '!' or end of line after the annotation but found " + quote(extra),
                   "the annotation " + quote(result.annotation) + " alone (the column is ignored)");
    }
  }
  return result;
}

ObjectState parse_state_line(const LineParser& lp) {
  std::vector<Field> fields;
  ObjectState state;
  state.id = lp.id_and_fields("state", "state name", fields);
  const std::string_view name = trim(fields[0].text);
  if (name.empty())
    lp.fail(fields[0].column, "expected state name but found " + describe_empty(fields, 0));
  state.name = std::string(name);

  std::vector<std::size_t> extras;  // indices of non-empty columns after the name
  for (std::size_t i = 1; i < fields.size(); ++i)
    if (!trim(fields[i].text).empty()) extras.push_back(i);
  if (extras.empty()) return state;

  const Field& f = fields[extras[0]];
  const std::size_t lead = f.text.find_first_not_of(" \t\r\f\v");
  const std::string_view q = trim(f.text);
  const std::size_t open_column = f.column + lead;
  const bool more = extras[0] + 1 < fields.size();
  const char open = q.front();
  if (open != '[' && open != '{')
    lp.fail(open_column,
            "expected '[' (relative object) or '{' (ingredients) but found " + quote_char(q));
  const char close = open == '[' ? ']' : '}';
  const std::size_t close_pos = q.find(close, 1);
  std::string_view inner;
  if (close_pos == std::string_view::npos) {
    inner = q.substr(1);
    const char other_close = open == '[' ? '}' : ']';
    if (!inner.empty() && inner.back() == other_close) inner.remove_suffix(1);
    lp.irregular(open_column,
                 std::string("expected '") + close + "' to close '" + open + "' but found " +
                     (more ? "tab" : "end of line"),
                 "'" + printable(std::string(1, open) + std::string(inner) + close, 40) + "'");
  } else {
    if (close_pos + 1 != q.size())
      lp.irregular(
          open_column + close_pos + 1,
          std::string("expected end of line after '") + close + "' but found " +
              quote(q.substr(close_pos + 1)),
          "'" + printable(q.substr(0, close_pos + 1), 40) + "' (the text after it is ignored)");
    inner = q.substr(1, close_pos - 1);
  }
  if (open == '[') {
    state.relative_object = std::string(trim(inner));
  } else {
    std::vector<std::string> ingredients;
    std::size_t p = 0;
    while (p <= inner.size()) {
      std::size_t comma = inner.find(',', p);
      if (comma == std::string_view::npos) comma = inner.size();
      const std::string_view item = trim(inner.substr(p, comma - p));
      if (!item.empty()) ingredients.emplace_back(item);  // empty items ("{a,}") are ignored
      p = comma + 1;
    }
    state.ingredients = std::move(ingredients);
  }
  for (std::size_t k = 1; k < extras.size(); ++k)
    lp.irregular(fields[extras[k]].column,
                 std::string("expected end of line after '") + close + "' but found " +
                     quote(trim(fields[extras[k]].text)),
                 "the state without this column");
  return state;
}

MotionNode parse_motion_line(const LineParser& lp) {
  std::vector<Field> fields;
  MotionNode motion;
  motion.type_id = lp.id_and_fields("motion", "motion type", fields);
  const std::string_view type = trim(fields[0].text);
  if (type.empty())
    lp.fail(fields[0].column, "expected motion type but found " + describe_empty(fields, 0));
  motion.type = std::string(type);
  for (std::size_t i = 1; i < fields.size(); ++i) {
    const std::string_view t = trim(fields[i].text);
    if (!t.empty()) motion.time.emplace_back(t);
  }
  return motion;
}

/// Iterates over the lines of a text: strips '\n', trailing blanks (incl. '\r')
/// and a leading UTF-8 byte order mark.
class Lines {
 public:
  explicit Lines(std::string_view text) : text_(text) {
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") text_.remove_prefix(3);
  }

  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    const std::size_t nl = text_.find('\n', pos_);
    const std::size_t end = nl == std::string_view::npos ? text_.size() : nl;
    line = text_.substr(pos_, end - pos_);
    while (!line.empty() && is_blank(line.back())) line.remove_suffix(1);
    pos_ = nl == std::string_view::npos ? text_.size() : nl + 1;
    ++number_;
    return true;
  }

  std::size_t number() const { return number_; }

  /// Line and column just after the last byte (where "end of file" is).
  std::pair<std::size_t, std::size_t> end_position() const {
    std::size_t line = 1;
    std::size_t column = 1;
    for (char c : text_) {
      if (c == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    return {line, column};
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t number_ = 0;
};

/// `# Source: x` -> "x"; other comments -> nullopt.
std::optional<std::string> source_of_comment(std::string_view line) {
  std::string_view rest = trim(line.substr(1));
  constexpr std::string_view tag = "source:";
  if (rest.size() < tag.size()) return std::nullopt;
  for (std::size_t i = 0; i < tag.size(); ++i) {
    char c = rest[i];
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    if (c != tag[i]) return std::nullopt;
  }
  return std::string(trim(rest.substr(tag.size())));
}

void check_end_marker(const LineParser& lp, std::string_view line) {
  if (line.size() < 2 || line[1] != '/')
    return lp.irregular(2, "expected '//' but found " + quote_char(line.substr(1)), "'//'");
  if (line.size() > 2)
    lp.irregular(3, "expected end of line after '//' but found " + quote(line.substr(2)),
                 "'//' (the text after it is ignored)");
}

/// Lenient: blanks and UTF-8 byte order marks before the line letter of a
/// FOON line are removed (with a warning). Returns the number of bytes removed.
std::size_t strip_line_start(std::string_view& line, const std::string& source, std::size_t number,
                             std::vector<ParseError>& normalized) {
  std::string_view rest = line;
  while (!rest.empty()) {
    if (is_blank(rest.front())) {
      rest.remove_prefix(1);
    } else if (rest.substr(0, 3) == "\xEF\xBB\xBF") {
      rest.remove_prefix(3);
    } else {
      break;
    }
  }
  if (rest.size() == line.size() || rest.empty()) return 0;
  const char c = rest.front();
  if (c != 'O' && c != 'S' && c != 'M' && c != '/' && c != '#') return 0;
  normalized.emplace_back(source, number, 1,
                          "expected 'O', 'S', 'M' or '//' but found " + quote_char(line) +
                              "; read as the line without what comes before " + quote_char(rest));
  const std::size_t removed = line.size() - rest.size();
  line = rest;
  return removed;
}

class GraphBuilder {
 public:
  GraphBuilder(const std::string& source, const ReadOptions& options,
               std::vector<ParseError>* skipped, std::vector<UnitSourceLines>* lines)
      : source_(source), options_(options), skipped_(skipped), lines_(lines) {}

  void object(ParsedObject object) {
    if (discarding_) return;
    (motion_ ? outputs_ : inputs_).push_back(std::move(object));
    current_ = motion_ ? &outputs_ : &inputs_;
  }

  /// Checked before the S line itself is parsed, so that the position error wins.
  void check_state_allowed(const LineParser& lp) const {
    if (discarding_) return;
    if (current_ == nullptr || current_->empty())
      lp.fail(1, motion_ ? "expected an 'O' line before 'S' (states follow their object; "
                           "the previous line is an 'M' line)"
                         : "expected an 'O' line before 'S' (states follow their object)");
  }

  void state(ObjectState state) {
    if (discarding_) return;
    current_->back().node.states.push_back(std::move(state));
  }

  /// An O/S/M line the lenient reader cannot read: its unit is malformed.
  void line_error(ParseError error) {
    if (!discarding_) unit_error(std::move(error));
  }

  bool discarding() const { return discarding_; }

  void motion(const LineParser& lp, MotionNode motion) {
    if (discarding_) return;
    if (motion_)
      return unit_error(ParseError(
          source_, lp.number(), 1,
          "expected '//' to end the unit before another 'M' line (the unit's 'M' is on line " +
              std::to_string(motion_line_) + ")"));
    if (inputs_.empty())
      return unit_error(
          ParseError(source_, lp.number(), 1, "expected at least one input 'O' line before 'M'"));
    motion_ = std::move(motion);
    motion_line_ = lp.number();
    current_ = nullptr;
  }

  /// Ends the unit at `//` (or at end of file: `where` = "end of file").
  void end_unit(std::size_t line, std::size_t column, const char* where) {
    if (discarding_) return reset();
    if (!motion_ && inputs_.empty()) return reset();  // empty unit (leading `//`, `//` twice)
    if (!motion_) {
      unit_error(ParseError(source_, line, column,
                            std::string("expected an 'M' line before ") + where +
                                " (the unit has " + std::to_string(inputs_.size()) +
                                " object(s) but no motion)"));
      return reset();
    }
    if (outputs_.empty()) {
      unit_error(ParseError(source_, line, column,
                            std::string("expected at least one output 'O' line after 'M' (line ") +
                                std::to_string(motion_line_) + ") but found " + where));
      return reset();
    }
    FunctionalUnit unit;
    unit.motion = std::move(*motion_);
    UnitSourceLines unit_lines;
    unit_lines.first = inputs_.front().line;
    unit_lines.motion = motion_line_;
    for (auto* side : {&inputs_, &outputs_}) {
      auto& target = side == &inputs_ ? unit.inputs : unit.outputs;
      auto& target_lines = side == &inputs_ ? unit_lines.inputs : unit_lines.outputs;
      target.reserve(side->size());
      for (auto& parsed : *side) {
        target.push_back(UnitObject{graph_.add_object(parsed.node), parsed.in_motion,
                                    std::move(parsed.annotation)});
        target_lines.push_back(parsed.line);
      }
    }
    graph_.add_unit(std::move(unit));
    if (lines_ != nullptr) lines_->push_back(std::move(unit_lines));
    reset();
  }

  FoonGraph& graph() { return graph_; }

 private:
  /// A unit malformed as a whole: throw, or (skip_invalid_units) drop it up to its `//`.
  void unit_error(ParseError error) {
    if (!options_.skip_invalid_units) throw error;
    if (skipped_ != nullptr) skipped_->push_back(std::move(error));
    discarding_ = true;
  }

  void reset() {
    inputs_.clear();
    outputs_.clear();
    motion_.reset();
    current_ = nullptr;
    discarding_ = false;
  }

  const std::string& source_;
  const ReadOptions& options_;
  std::vector<ParseError>* skipped_;
  std::vector<UnitSourceLines>* lines_;
  FoonGraph graph_;
  std::vector<ParsedObject> inputs_;
  std::vector<ParsedObject> outputs_;
  std::optional<MotionNode> motion_;
  std::size_t motion_line_ = 0;
  std::vector<ParsedObject>* current_ = nullptr;
  bool discarding_ = false;
};

/// The line loop of read_foon_string; `normalized` non-null: ReadOptions::normalize_lines.
FoonGraph read_lines(std::string_view text, const std::string& source_name,
                     const ReadOptions& options, std::vector<ParseError>* skipped,
                     std::vector<UnitSourceLines>* unit_lines,
                     std::vector<ParseError>* normalized) {
  GraphBuilder builder(source_name, options, skipped, unit_lines);
  Lines lines(text);
  std::string_view line;
  while (lines.next(line)) {
    if (line.empty()) continue;
    const std::size_t offset =
        normalized ? strip_line_start(line, source_name, lines.number(), *normalized) : 0;
    const LineParser lp(source_name, lines.number(), line, normalized, offset);
    const char kind = line[0];
    if (kind != '#' && kind != '/' && kind != 'O' && kind != 'S' && kind != 'M')
      lp.fail(1, "expected 'O', 'S', 'M' or '//' but found " + quote_char(line));
    if (kind == 'S') builder.check_state_allowed(lp);
    if (normalized != nullptr && builder.discarding() && kind != '/' && kind != '#') continue;
    try {
      switch (kind) {
        case '#':
          if (auto source = source_of_comment(line)) builder.graph().add_source(*source);
          break;
        case '/':
          check_end_marker(lp, line);
          builder.end_unit(lines.number(), 1 + offset, "'//'");
          break;
        case 'O':
          builder.object(parse_object_line(lp));
          break;
        case 'S':
          builder.state(parse_state_line(lp));
          break;
        default:  // 'M'
          builder.motion(lp, parse_motion_line(lp));
      }
    } catch (const ParseError& e) {
      if (normalized == nullptr) throw;
      builder.line_error(e);
    }
  }
  const auto [end_line, end_column] = lines.end_position();
  builder.end_unit(end_line, end_column, "end of file");
  return std::move(builder.graph());
}

std::string read_whole_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw IoError("cannot read " + path.string() + ": is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot open " + path.string() + " for reading");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw IoError("error while reading " + path.string());
  return std::move(buffer).str();
}

}  // namespace

FoonGraph read_foon_string(std::string_view text, const std::string& source_name) {
  return read_foon_string(text, source_name, ReadOptions{});
}

ReadOptions lenient_read_options() {
  ReadOptions options;
  options.skip_invalid_units = true;
  options.normalize_lines = true;
  return options;
}

FoonGraph read_foon_string(std::string_view text, const std::string& source_name,
                           const ReadOptions& options, std::vector<ParseError>* skipped,
                           std::vector<UnitSourceLines>* unit_lines) {
  if (options.normalize_lines) {
    ReadReport report;
    FoonGraph graph = read_foon_string(text, source_name, options, report);
    if (skipped != nullptr)
      skipped->insert(skipped->end(), report.units_left_out.begin(), report.units_left_out.end());
    if (unit_lines != nullptr)
      unit_lines->insert(unit_lines->end(), report.unit_lines.begin(), report.unit_lines.end());
    return graph;
  }
  return read_lines(text, source_name, options, skipped, unit_lines, nullptr);
}

FoonGraph read_foon_string(std::string_view text, const std::string& source_name,
                           const ReadOptions& options, ReadReport& report) {
  return read_lines(text, source_name, options, &report.units_left_out, &report.unit_lines,
                    options.normalize_lines ? &report.normalized : nullptr);
}

FoonGraph read_foon_file(const std::filesystem::path& path) {
  return read_foon_string(read_whole_file(path), path.string());
}

FoonGraph read_foon_file(const std::filesystem::path& path, const ReadOptions& options,
                         std::vector<ParseError>* skipped,
                         std::vector<UnitSourceLines>* unit_lines) {
  return read_foon_string(read_whole_file(path), path.string(), options, skipped, unit_lines);
}

FoonGraph read_foon_file(const std::filesystem::path& path, const ReadOptions& options,
                         ReadReport& report) {
  return read_foon_string(read_whole_file(path), path.string(), options, report);
}

std::vector<ObjectNode> read_object_list_string(std::string_view text,
                                                const std::string& source_name) {
  std::vector<ObjectNode> objects;
  bool may_add_state = false;
  Lines lines(text);
  std::string_view line;
  while (lines.next(line)) {
    if (line.empty() || line[0] == '#') continue;
    const LineParser lp(source_name, lines.number(), line);
    switch (line[0]) {
      case '/':
        check_end_marker(lp, line);
        may_add_state = false;
        break;
      case 'O':
        objects.push_back(parse_object_line(lp).node);
        may_add_state = true;
        break;
      case 'S': {
        if (!may_add_state)
          lp.fail(1, "expected an 'O' line before 'S' (states follow their object)");
        objects.back().states.push_back(parse_state_line(lp));
        break;
      }
      case 'M':
        lp.fail(1, "expected 'O', 'S' or '//' but found 'M' (an object list has no motion lines)");
      default:
        lp.fail(1, "expected 'O', 'S' or '//' but found " + quote_char(line));
    }
  }
  return objects;
}

std::vector<ObjectNode> read_object_list_file(const std::filesystem::path& path) {
  return read_object_list_string(read_whole_file(path), path.string());
}

}  // namespace foon
