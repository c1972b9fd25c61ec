// PDDL parser: a lexer into a token vector (with positions and comments), then
// a recursive-descent parser that builds the model and checks it on the fly.
//
// Checks that need declarations made later in the file (a type used in
// :predicates before :types) are deferred to the end of the domain's header
// sections; every header section must precede the first action (as Fast
// Downward requires), so actions, :init and :goal are checked as they are read.
#include "foon/pddl/parser.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include "foon/error.hpp"

namespace foon::pddl {
namespace {

// ---- lexer ------------------------------------------------------------------

struct Token {
  enum class Kind { LParen, RParen, Symbol, End };
  Kind kind = Kind::End;
  std::string_view text;  ///< lower case (Symbol only), a view of Parser::lowered_
  std::size_t line = 0;
  std::size_t column = 0;

  std::string str() const { return std::string(text); }
};

struct Comment {
  std::size_t line = 0;
  std::size_t next_token = 0;  ///< index of the first token after the comment
  bool own_line = false;       ///< no token before it on its line
  std::string text;            ///< without the ';'s, trimmed
};

struct Lexed {
  std::vector<Token> tokens;  ///< always ends with one End token
  std::vector<Comment> comments;
};

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}

bool is_printable(char c) {
  const auto u = static_cast<unsigned char>(c);
  return u >= 0x21 && u <= 0x7e;
}

char to_lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

std::string escape_byte(unsigned char u) {
  static const char* hex = "0123456789abcdef";
  std::string out = "\\x";
  out += hex[u >> 4];
  out += hex[u & 0xf];
  return out;
}

std::string clean_comment(std::string_view raw) {
  std::size_t b = 0;
  while (b < raw.size() && raw[b] == ';') ++b;
  std::string out;
  for (std::size_t i = b; i < raw.size(); ++i) {
    const auto u = static_cast<unsigned char>(raw[i]);
    out += (u < 0x20 || u == 0x7f) ? ' ' : raw[i];
  }
  const auto first = out.find_first_not_of(' ');
  if (first == std::string::npos) return {};
  const auto last = out.find_last_not_of(' ');
  return out.substr(first, last - first + 1);
}

std::string lower_case(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = to_lower(c);
  return out;
}

/// `lowered` is `text` in lower case; tokens are views of it, comments copies of `text`.
Lexed lex(std::string_view text, std::string_view lowered, const std::string& file) {
  Lexed out;
  out.tokens.reserve(text.size() / 3 + 1);
  std::size_t line = 1;
  std::size_t column = 1;
  std::size_t last_token_line = 0;
  std::size_t i = 0;
  const std::size_t n = text.size();
  while (i < n) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      column = 1;
      ++i;
    } else if (is_space(c)) {
      ++column;
      ++i;
    } else if (c == ';') {
      const std::size_t start = i;
      while (i < n && text[i] != '\n') ++i;
      Comment comment;
      comment.line = line;
      comment.next_token = out.tokens.size();
      comment.own_line = last_token_line != line;
      comment.text = clean_comment(text.substr(start, i - start));
      out.comments.push_back(std::move(comment));
      column += i - start;
    } else if (c == '(' || c == ')') {
      Token t;
      t.kind = c == '(' ? Token::Kind::LParen : Token::Kind::RParen;
      t.line = line;
      t.column = column;
      out.tokens.push_back(std::move(t));
      last_token_line = line;
      ++column;
      ++i;
    } else if (!is_printable(c)) {
      throw ParseError(file, line, column,
                       "invalid character '" + escape_byte(static_cast<unsigned char>(c)) +
                           "' (only printable ASCII is allowed outside comments)");
    } else {
      Token t;
      t.kind = Token::Kind::Symbol;
      t.line = line;
      t.column = column;
      const std::size_t start = i;
      while (i < n && is_printable(text[i]) && text[i] != '(' && text[i] != ')' && text[i] != ';') {
        ++i;
      }
      t.text = lowered.substr(start, i - start);
      column += i - start;
      out.tokens.push_back(std::move(t));
      last_token_line = line;
    }
  }
  Token end;
  end.kind = Token::Kind::End;
  end.line = line;
  end.column = column;
  out.tokens.push_back(std::move(end));
  return out;
}

// ---- names ------------------------------------------------------------------

bool is_name(std::string_view s) {
  if (s.empty() || !(s[0] >= 'a' && s[0] <= 'z')) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
  });
}

bool is_variable(std::string_view s) {
  return s.size() >= 2 && s[0] == '?' && is_name(s.substr(1));
}

bool is_connective(std::string_view s) {
  return s == "and" || s == "or" || s == "not" || s == "imply" || s == "exists" || s == "forall" ||
         s == "when" || s == "either";
}

bool is_numeric_effect(std::string_view s) {
  return s == "increase" || s == "decrease" || s == "assign" || s == "scale-up" ||
         s == "scale-down";
}

bool is_numeric_comparison(std::string_view s) {
  return s == "<" || s == ">" || s == "<=" || s == ">=";
}

// Requirement labels (without ':'): supported, accepted for the supported part
// only, or rejected with the reason.
enum class RequirementSupport { Supported, Unsupported, Unknown };

RequirementSupport requirement_support(const std::string& label, std::string* what) {
  static const std::unordered_set<std::string> supported = {"strips",
                                                            "typing",
                                                            "negative-preconditions",
                                                            "disjunctive-preconditions",
                                                            "equality",
                                                            "existential-preconditions",
                                                            "quantified-preconditions",
                                                            "adl",
                                                            "negation"};
  static const std::unordered_map<std::string, std::string> unsupported = {
      {"conditional-effects", "conditional effects"},
      {"universal-preconditions", "universal preconditions ('forall')"},
      {"fluents", "numeric fluents"},
      {"numeric-fluents", "numeric fluents"},
      {"object-fluents", "object fluents"},
      {"durative-actions", "durative actions"},
      {"duration-inequalities", "durative actions"},
      {"continuous-effects", "continuous effects"},
      {"derived-predicates", "derived predicates"},
      {"timed-initial-literals", "timed initial literals"},
      {"preferences", "preferences"},
      {"constraints", "constraints"},
      {"action-costs", "action costs"},
  };
  if (supported.count(label)) return RequirementSupport::Supported;
  const auto it = unsupported.find(label);
  if (it != unsupported.end()) {
    *what = it->second;
    return RequirementSupport::Unsupported;
  }
  return RequirementSupport::Unknown;
}

// ---- parser -----------------------------------------------------------------

class Parser {
 public:
  Parser(std::string_view text, std::string file)
      : file_(std::move(file)),
        lowered_(lower_case(text)),
        lexed_(lex(text, lowered_, file_)),
        toks_(lexed_.tokens) {}

  Domain domain();
  Problem problem(const Domain* domain);

 private:
  using Kind = Token::Kind;

  // -- token access and errors
  const Token& peek(std::size_t ahead = 0) const {
    return toks_[std::min(pos_ + ahead, toks_.size() - 1)];
  }
  const Token& advance() {
    const Token& t = toks_[pos_];
    if (pos_ + 1 < toks_.size()) ++pos_;
    return t;
  }
  bool at_symbol(const char* s, std::size_t ahead = 0) const {
    const Token& t = peek(ahead);
    return t.kind == Kind::Symbol && t.text == s;
  }
  bool at_section(const char* keyword) const {
    return peek().kind == Kind::LParen && at_symbol(keyword, 1);
  }

  [[noreturn]] void fail(const Token& t, const std::string& message) const {
    throw ParseError(file_, t.line, t.column, message);
  }

  static std::string describe(const Token& t) {
    switch (t.kind) {
      case Kind::LParen:
        return "'('";
      case Kind::RParen:
        return "')'";
      case Kind::End:
        return "end of file";
      case Kind::Symbol:
        break;
    }
    if (t.text.size() > 40) return "'" + std::string(t.text.substr(0, 37)) + "...'";
    return "'" + t.str() + "'";
  }

  // Messages are only composed on failure: the helpers take string_views.
  [[noreturn]] void fail_expected(std::string_view expected) const {
    fail(peek(), "expected " + std::string(expected) + " but found " + describe(peek()));
  }

  void expect_open(std::string_view what) {
    if (peek().kind != Kind::LParen) fail_expected("'(' to start " + std::string(what));
    advance();
  }

  /// Expects the ')' closing what was opened with `prefix` + `name` ("(:action" "pick");
  /// `alternatives` names what else could have come ("'(' to start a condition").
  void expect_close_of(std::string_view prefix, std::string_view name,
                       std::string_view alternatives = {}) {
    if (peek().kind != Kind::RParen) {
      std::string e;
      if (!alternatives.empty()) {
        e += alternatives;
        e += " or ";
      }
      e += "')' to close '";
      e += prefix;
      e += name;
      e += "'";
      fail_expected(e);
    }
    advance();
  }
  void expect_close(std::string_view opened, std::string_view alternatives = {}) {
    expect_close_of(opened, {}, alternatives);
  }

  void expect_symbol(const char* word, const std::string& hint = "") {
    if (!at_symbol(word)) {
      fail(peek(),
           "expected '" + std::string(word) + "'" + hint + " but found " + describe(peek()));
    }
    advance();
  }

  /// A name (not a variable, not a keyword); returns it lower case.
  std::string expect_name(std::string_view what) {
    const Token& t = peek();
    if (t.kind != Kind::Symbol) fail_expected(what);
    if (!is_name(t.text)) {
      fail(t, "expected " + std::string(what) + " but found " + describe(t) + name_hint(t));
    }
    advance();
    return t.str();
  }

  std::string expect_variable(std::string_view what) {
    const Token& t = peek();
    if (t.kind != Kind::Symbol) fail_expected(what);
    if (!is_variable(t.text)) {
      std::string hint;
      if (is_name(t.text))
        hint = " (variables start with '?')";
      else if (!t.text.empty() && t.text[0] == '?')
        hint = name_hint(t);
      fail(t, "expected " + std::string(what) + " but found " + describe(t) + hint);
    }
    advance();
    return t.str();
  }

  static std::string name_hint(const Token& t) {
    if (t.text.empty()) return "";
    if (t.text[0] == '?') return " (a variable is not allowed here)";
    if (t.text[0] == ':') return "";
    return " (a name starts with a letter and has only letters, digits, '-' and '_')";
  }

  [[noreturn]] void fail_nesting() const {
    fail(peek(), "nesting deeper than " + std::to_string(kMaxNesting) + " levels");
  }

  void expect_end(const char* what) {
    if (peek().kind != Kind::End) {
      fail(peek(),
           "unexpected " + describe(peek()) + " after the end of the " + what + " definition");
    }
  }

  // -- typed lists
  struct TypedItem {
    TypedName name;
    std::size_t name_token = 0;
    std::size_t type_token = 0;  ///< 0: no '- type' (token 0 is always the opening '(')
  };
  std::vector<TypedItem> typed_list(bool variables, std::string_view item_what,
                                    std::string_view opened, std::string_view opened_name = {});

  // -- declarations known so far
  bool type_known(const std::string& type) const { return type.empty() || types_.count(type); }
  void check_type(std::size_t token, const std::string& type) const {
    if (!checks_types_ || type_known(type)) return;
    fail(toks_[token], "undefined type '" + type + "'" + where_suffix() +
                           (domain_mode_ ? " (declare it in :types)" : ""));
  }
  /// Type references seen in header sections, checked once all headers are read.
  void defer_or_check_type(std::size_t token, const std::string& type) {
    if (type.empty()) return;
    if (domain_mode_ && !headers_done_) {
      deferred_types_.emplace_back(token, type);
    } else {
      check_type(token, type);
    }
  }
  void finish_headers();

  std::string where_suffix() const { return where_.empty() ? "" : " in " + where_; }

  // -- conditions, atoms, terms, effects
  Condition condition(std::size_t depth);
  Condition top_condition(bool allow_empty);
  Atom atom_after_open();
  std::string term(std::string_view what);
  void check_term(const Token& t);
  void effect(Action& action, std::size_t depth);
  std::vector<TypedName> variable_list(std::string_view opened);

  // -- sections
  void requirements(std::vector<std::string>* out);
  void types_section(Domain& d);
  void constants_section(Domain& d);
  void predicates_section(Domain& d);
  void action_section(Domain& d, std::size_t open_token);
  void init_section(Problem& p);

  std::string comment_before(std::size_t token) const;
  std::string comment_after(std::size_t token) const;

  std::string file_;
  const std::string lowered_;  ///< the input in lower case; tokens are views of it
  Lexed lexed_;
  const std::vector<Token>& toks_;
  std::size_t pos_ = 0;

  bool domain_mode_ = true;
  bool headers_done_ = false;
  bool checks_types_ = true;       ///< types_ is complete
  bool checks_predicates_ = true;  ///< predicates_ is complete
  bool checks_names_ = true;       ///< names_ (constants, objects) is complete
  bool ground_only_ = false;       ///< no variables allowed (in :init)
  std::string where_;              ///< "action 'pick'", ":goal", ":init"

  std::unordered_map<std::string, std::size_t> types_;        ///< name -> declaring token
  std::unordered_map<std::string, std::string> type_parent_;  ///< name -> parent ("" object)
  std::vector<std::string> type_order_;                       ///< declared types in order
  std::unordered_map<std::string, std::size_t> predicates_;   ///< name -> arity
  std::unordered_set<std::string> names_;                     ///< constants (+ objects)
  std::unordered_set<std::string> constants_;
  std::vector<std::pair<std::size_t, std::string>> deferred_types_;
  std::unordered_map<std::string, std::size_t> action_lines_;
  std::vector<TypedName> scope_;  ///< variables in scope (innermost last)
};

std::vector<Parser::TypedItem> Parser::typed_list(bool variables, std::string_view item_what,
                                                  std::string_view opened,
                                                  std::string_view opened_name) {
  std::vector<TypedItem> items;
  std::size_t pending = 0;  // first item still without an explicit type
  for (;;) {
    const Token& t = peek();
    if (t.kind == Kind::RParen) break;
    if (t.kind != Kind::Symbol) {
      fail_expected(std::string(item_what) + ", '- TYPE' or ')' to close '" + std::string(opened) +
                    std::string(opened_name) + "'");
    }
    if (t.text == "-") {
      if (pending == items.size()) fail(t, "expected " + std::string(item_what) + " before '-'");
      advance();
      const Token& ty = peek();
      if (ty.kind == Kind::LParen && at_symbol("either", 1)) {
        fail(peek(1), "'either' types are not supported; declare a common parent type in :types");
      }
      const std::size_t type_token = pos_;
      std::string type = expect_name("a type name after '-'");
      if (type == "object") type.clear();
      for (std::size_t i = pending; i < items.size(); ++i) {
        items[i].name.type = type;
        items[i].type_token = type_token;
      }
      pending = items.size();
      continue;
    }
    TypedItem item;
    item.name_token = pos_;
    item.name.name = variables ? expect_variable(item_what) : expect_name(item_what);
    items.push_back(std::move(item));
  }
  return items;
}

void Parser::finish_headers() {
  headers_done_ = true;
  for (const auto& [token, type] : deferred_types_) check_type(token, type);
  // Cycles: walking up from any type must reach `object`. A walk stops at a
  // type an earlier walk reached `object` from, so each type is walked over
  // once (linear in the types, however deep the hierarchy).
  enum class Walk : char { OnThisWalk, ReachesObject };
  std::unordered_map<std::string, Walk> walked;
  std::vector<const std::string*> walk;
  for (const std::string& name : type_order_) {
    const std::size_t token = types_.at(name);
    const std::string* t = &name;
    walk.clear();
    while (!t->empty()) {
      const auto [it, fresh] = walked.emplace(*t, Walk::OnThisWalk);
      if (!fresh && it->second == Walk::ReachesObject) break;
      if (!fresh) fail(toks_[token], "type '" + name + "' is its own ancestor (cycle in :types)");
      walk.push_back(t);
      t = &type_parent_.at(*t);
    }
    for (const std::string* w : walk) walked[*w] = Walk::ReachesObject;
  }
}

// ---- comments ---------------------------------------------------------------

std::string Parser::comment_before(std::size_t token) const {
  std::string out;
  const auto& cs = lexed_.comments;
  auto it = std::lower_bound(cs.begin(), cs.end(), token,
                             [](const Comment& c, std::size_t t) { return c.next_token < t; });
  for (; it != cs.end() && it->next_token == token; ++it) {
    if (!it->own_line || it->text.empty()) continue;
    if (!out.empty()) out += '\n';
    out += it->text;
  }
  return out;
}

std::string Parser::comment_after(std::size_t token) const {
  const auto& cs = lexed_.comments;
  auto it = std::lower_bound(cs.begin(), cs.end(), token + 1,
                             [](const Comment& c, std::size_t t) { return c.next_token < t; });
  if (it != cs.end() && it->next_token == token + 1 && !it->own_line &&
      it->line == toks_[token].line) {
    return it->text;
  }
  return {};
}

// ---- terms, atoms, conditions -------------------------------------------------

void Parser::check_term(const Token& t) {
  if (is_variable(t.text)) {
    if (ground_only_) fail(t, "variable '" + t.str() + "' is not allowed" + where_suffix());
    for (auto it = scope_.rbegin(); it != scope_.rend(); ++it) {
      if (it->name == t.text) return;
    }
    fail(t, "undefined variable '" + t.str() + "'" + where_suffix());
  }
  if (!is_name(t.text)) {
    fail(t, "expected a term (a name or a ?variable) but found " + describe(t) + name_hint(t));
  }
  if (!checks_names_ || names_.count(t.str())) return;
  if (domain_mode_) {
    fail(t, "undefined constant '" + t.str() + "'" + where_suffix() +
                " (an action can only name constants declared in :constants)");
  }
  fail(t, "undefined object '" + t.str() + "'" + where_suffix() +
              " (not an object of the problem nor a constant of the domain)");
}

std::string Parser::term(std::string_view what) {
  const Token& t = peek();
  if (t.kind == Kind::LParen) {
    fail(t, "function terms are not supported (no :fluents): expected " + std::string(what) +
                " but found '('");
  }
  if (t.kind != Kind::Symbol) fail_expected(what);
  check_term(t);
  advance();
  return t.str();
}

// After '(' with the predicate name as the next token.
Atom Parser::atom_after_open() {
  const Token& head = peek();
  if (head.kind == Kind::Symbol && is_connective(head.text)) {
    fail(head, "expected a predicate name but found '" + head.str() + "'");
  }
  Atom atom;
  atom.predicate = expect_name("a predicate name");
  std::optional<std::size_t> arity;
  if (checks_predicates_) {
    const auto it = predicates_.find(atom.predicate);
    if (it == predicates_.end()) {
      fail(head, "undefined predicate '" + atom.predicate + "'" + where_suffix());
    }
    arity = it->second;
  }
  while (peek().kind == Kind::Symbol) atom.args.push_back(term("a term"));
  if (peek().kind == Kind::LParen) {
    fail(peek(),
         "function terms are not supported (no :fluents): expected a term or ')' to "
         "close '(" +
             atom.predicate + "' but found '('");
  }
  expect_close_of("(", atom.predicate, "a term");
  if (arity && *arity != atom.args.size()) {
    fail(head, "predicate '" + atom.predicate + "' takes " + std::to_string(*arity) +
                   (*arity == 1 ? " argument" : " arguments") + " but is given " +
                   std::to_string(atom.args.size()) + where_suffix());
  }
  return atom;
}

std::vector<TypedName> Parser::variable_list(std::string_view opened) {
  std::vector<TypedName> out;
  std::unordered_set<std::string> seen;
  for (TypedItem& item : typed_list(true, "a variable", opened)) {
    if (!seen.insert(item.name.name).second) {
      fail(toks_[item.name_token], "duplicate variable '" + item.name.name + "'" + where_suffix());
    }
    if (item.type_token) check_type(item.type_token, item.name.type);
    out.push_back(std::move(item.name));
  }
  return out;
}

Condition Parser::top_condition(bool allow_empty) {
  if (allow_empty && peek().kind == Kind::LParen && peek(1).kind == Kind::RParen) {
    advance();
    advance();
    return Condition::make_true();
  }
  return condition(0);
}

Condition Parser::condition(std::size_t depth) {
  if (depth > kMaxNesting) fail_nesting();
  if (peek().kind != Kind::LParen) fail_expected("'(' to start a condition");
  advance();
  const Token& head = peek();
  if (head.kind != Kind::Symbol) {
    std::string hint;
    if (head.kind == Kind::RParen) hint = " ('()' is only allowed as a whole precondition)";
    fail(head,
         "expected a predicate or a connective (and, or, not, imply, exists, =) after '(' "
         "but found " +
             describe(head) + hint);
  }
  const std::string_view h = head.text;
  if (h == "and" || h == "or") {
    advance();
    std::vector<Condition> children;
    while (peek().kind == Kind::LParen) children.push_back(condition(depth + 1));
    expect_close_of("(", h, "'(' to start a condition");
    if (h == "and") {
      return children.empty() ? Condition::make_true() : Condition::make_and(std::move(children));
    }
    return Condition::make_or(std::move(children));
  }
  if (h == "not") {
    advance();
    Condition child = condition(depth + 1);
    expect_close("(not", "");
    return Condition::make_not(std::move(child));
  }
  if (h == "imply") {
    advance();
    Condition premise = condition(depth + 1);
    Condition conclusion = condition(depth + 1);
    expect_close("(imply");
    std::vector<Condition> parts;
    parts.push_back(Condition::make_not(std::move(premise)));
    parts.push_back(std::move(conclusion));
    return Condition::make_or(std::move(parts));
  }
  if (h == "exists") {
    advance();
    expect_open("the variable list of 'exists'");
    const Token& first = peek();
    std::vector<TypedName> variables = variable_list("(exists (");
    if (variables.empty()) fail(first, "'exists' needs at least one variable");
    expect_close("(exists (");
    const std::size_t mark = scope_.size();
    scope_.insert(scope_.end(), variables.begin(), variables.end());
    Condition child = condition(depth + 1);
    scope_.resize(mark);
    expect_close("(exists");
    return Condition::make_exists(std::move(variables), std::move(child));
  }
  if (h == "forall") {
    fail(head, "universal conditions ('forall' in a condition) are not supported");
  }
  if (h == "when") {
    fail(head, "'when' (a conditional effect) is not allowed in a condition");
  }
  if (h == "either") fail(head, "'either' is not allowed in a condition");
  if (is_numeric_comparison(h)) {
    fail(head, "numeric comparisons ('" + head.str() + "') are not supported (no :fluents)");
  }
  if (is_numeric_effect(h)) {
    fail(head,
         "numeric effects ('" + head.str() + "') are not supported (no :fluents or :action-costs)");
  }
  if (h == "=") {
    advance();
    std::string left = term("the first term of '='");
    std::string right = term("the second term of '='");
    expect_close("(=");
    return Condition::make_equals(std::move(left), std::move(right));
  }
  return Condition::make_atom(atom_after_open());
}

void Parser::effect(Action& action, std::size_t depth) {
  if (depth > kMaxNesting) fail_nesting();
  if (peek().kind != Kind::LParen) fail_expected("'(' to start an effect");
  advance();
  const Token& head = peek();
  if (head.kind != Kind::Symbol) {
    fail_expected("an atom, 'and' or 'not' after '(' in an effect");
  }
  const std::string_view h = head.text;
  if (h == "and") {
    advance();
    while (peek().kind == Kind::LParen) effect(action, depth + 1);
    expect_close("(and", "'(' to start an effect");
    return;
  }
  if (h == "not") {
    advance();
    expect_open("the atom of 'not'");
    const Token& inner = peek();
    if (inner.kind == Kind::Symbol && (is_connective(inner.text) || inner.text == "=")) {
      fail(inner, "only an atom can be negated in an effect, found '" + inner.str() + "'");
    }
    action.del.push_back(atom_after_open());
    expect_close("(not");
    return;
  }
  if (h == "when") fail(head, "conditional effects ('when') are not supported");
  if (h == "forall") fail(head, "universal effects ('forall' in an effect) are not supported");
  if (is_numeric_effect(h)) {
    fail(head,
         "numeric effects ('" + head.str() + "') are not supported (no :action-costs or :fluents)");
  }
  if (h == "or" || h == "exists" || h == "imply" || h == "=" || h == "either" ||
      is_numeric_comparison(h)) {
    fail(head, "'" + head.str() +
                   "' is not allowed in an effect (effects are atoms and (not atom), "
                   "possibly in 'and')");
  }
  action.add.push_back(atom_after_open());
}

// ---- domain -----------------------------------------------------------------

void Parser::requirements(std::vector<std::string>* out) {
  advance();  // :requirements
  while (peek().kind == Kind::Symbol) {
    const Token& t = peek();
    if (t.text.size() < 2 || t.text[0] != ':') {
      fail(t, "expected a requirement such as ':strips' but found " + describe(t));
    }
    const std::string label(t.text.substr(1));
    std::string what;
    switch (requirement_support(label, &what)) {
      case RequirementSupport::Supported:
        break;
      case RequirementSupport::Unsupported:
        fail(t, "requirement '" + t.str() + "' is not supported (" + what + ")");
      case RequirementSupport::Unknown:
        fail(t, "unknown requirement '" + t.str() + "'");
    }
    if (out) out->push_back(label);
    advance();
  }
  expect_close("(:requirements", "a requirement");
}

void Parser::types_section(Domain& d) {
  advance();  // :types
  for (TypedItem& item : typed_list(false, "a type name", "(:types")) {
    if (item.name.name == "object") {
      if (!item.name.type.empty()) {
        fail(toks_[item.name_token], "type 'object' cannot have a parent type");
      }
      continue;  // implicit root type
    }
    if (item.name.name == "number") {
      fail(toks_[item.name_token], "'number' is a reserved type name");
    }
    if (types_.count(item.name.name)) {
      fail(toks_[item.name_token], "type '" + item.name.name + "' is declared twice");
    }
    types_.emplace(item.name.name, item.name_token);
    type_order_.push_back(item.name.name);
    type_parent_.emplace(item.name.name, item.name.type);
    if (item.type_token) defer_or_check_type(item.type_token, item.name.type);
    d.types.push_back(std::move(item.name));
  }
  expect_close("(:types");
}

void Parser::constants_section(Domain& d) {
  advance();  // :constants
  for (TypedItem& item : typed_list(false, "a constant name", "(:constants")) {
    if (!constants_.insert(item.name.name).second) {
      fail(toks_[item.name_token], "constant '" + item.name.name + "' is declared twice");
    }
    names_.insert(item.name.name);
    if (item.type_token) defer_or_check_type(item.type_token, item.name.type);
    d.constants.push_back(std::move(item.name));
  }
  expect_close("(:constants");
}

void Parser::predicates_section(Domain& d) {
  advance();  // :predicates
  while (peek().kind == Kind::LParen) {
    advance();
    const Token& name_token = peek();
    if (name_token.kind == Kind::Symbol && is_connective(name_token.text)) {
      fail(name_token, "'" + name_token.str() + "' is reserved and cannot name a predicate");
    }
    PredicateSchema p;
    p.name = expect_name("a predicate name");
    if (predicates_.count(p.name)) {
      fail(name_token, "predicate '" + p.name + "' is declared twice");
    }
    std::unordered_set<std::string> seen;
    for (TypedItem& item : typed_list(true, "a parameter variable", "(", p.name)) {
      if (!seen.insert(item.name.name).second) {
        fail(toks_[item.name_token],
             "duplicate parameter '" + item.name.name + "' of predicate '" + p.name + "'");
      }
      if (item.type_token) defer_or_check_type(item.type_token, item.name.type);
      p.parameters.push_back(std::move(item.name));
    }
    const std::size_t close = pos_;
    expect_close_of("(", p.name);
    p.comment = comment_after(close);
    predicates_.emplace(p.name, p.parameters.size());
    d.predicates.push_back(std::move(p));
  }
  expect_close("(:predicates", "'(' to start a predicate");
}

void Parser::action_section(Domain& d, std::size_t open_token) {
  advance();  // :action
  const Token& name_token = peek();
  Action a;
  a.name = expect_name("the action name");
  a.comment = comment_before(open_token);
  const auto [it, inserted] = action_lines_.emplace(a.name, name_token.line);
  if (!inserted) {
    fail(name_token, "action '" + a.name + "' is declared twice (first on line " +
                         std::to_string(it->second) + ")");
  }
  where_ = "action '" + a.name + "'";
  scope_.clear();
  std::vector<std::string> remaining = {":parameters", ":precondition", ":effect"};
  auto expected_keys = [&remaining]() {
    std::string out;
    for (const auto& k : remaining) out += (out.empty() ? "'" : ", '") + k + "'";
    return out;
  };
  auto take = [&](const char* key) {
    while (!remaining.empty() && remaining.front() != key) remaining.erase(remaining.begin());
    if (!remaining.empty()) remaining.erase(remaining.begin());
  };
  if (at_symbol(":parameters")) {
    advance();
    take(":parameters");
    expect_open("the parameter list of action '" + a.name + "'");
    a.parameters = variable_list(":parameters (");
    expect_close(":parameters (");
    scope_ = a.parameters;
  }
  if (at_symbol(":precondition")) {
    advance();
    take(":precondition");
    a.precondition = top_condition(true);
  }
  if (at_symbol(":effect")) {
    advance();
    take(":effect");
    if (peek().kind == Kind::LParen && peek(1).kind == Kind::RParen) {
      advance();
      advance();
    } else {
      effect(a, 0);
    }
  }
  const Token& t = peek();
  if (t.kind == Kind::Symbol &&
      (t.text == ":parameters" || t.text == ":precondition" || t.text == ":effect")) {
    fail(t, "'" + t.str() + "' is out of place in action '" + a.name +
                "' (the order is :parameters, :precondition, :effect, each at most once)");
  }
  if (peek().kind != Kind::RParen) expect_close_of("(:action ", a.name, expected_keys());
  advance();
  where_.clear();
  scope_.clear();
  d.actions.push_back(std::move(a));
}

Domain Parser::domain() {
  domain_mode_ = true;
  Domain d;
  expect_open("the domain '(define (domain NAME) ...)'");
  expect_symbol("define");
  expect_open("'(domain NAME)'");
  if (at_symbol("problem"))
    fail(peek(), "expected 'domain' but found 'problem' (this is a problem file)");
  expect_symbol("domain");
  d.name = expect_name("the domain name");
  expect_close("(domain");

  std::unordered_set<std::string> seen;
  while (peek().kind == Kind::LParen) {
    const std::size_t open_token = pos_;
    advance();
    const Token& kw = peek();
    const std::string_view k = kw.kind == Kind::Symbol ? kw.text : std::string_view();
    const bool header =
        k == ":requirements" || k == ":types" || k == ":constants" || k == ":predicates";
    if (header) {
      if (headers_done_) fail(kw, "'" + kw.str() + "' must come before the first action");
      if (!seen.insert(kw.str()).second) fail(kw, "second '" + kw.str() + "' section");
      if (k == ":requirements")
        requirements(&d.requirements);
      else if (k == ":types")
        types_section(d);
      else if (k == ":constants")
        constants_section(d);
      else
        predicates_section(d);
    } else if (k == ":action") {
      if (!headers_done_) finish_headers();
      action_section(d, open_token);
    } else if (k == ":functions") {
      fail(kw, "functions (':functions', numeric fluents) are not supported");
    } else if (k == ":durative-action") {
      fail(kw, "durative actions (':durative-action') are not supported");
    } else if (k == ":derived") {
      fail(kw, "derived predicates (':derived') are not supported");
    } else if (k == ":constraints") {
      fail(kw, "constraints (':constraints') are not supported");
    } else {
      fail(kw,
           "expected a domain section (:requirements, :types, :constants, :predicates, "
           ":action) but found " +
               describe(kw));
    }
  }
  if (!headers_done_) finish_headers();
  expect_close("(define", "'(' to start a section");
  expect_end("domain");
  return d;
}

// ---- problem ------------------------------------------------------------------

void Parser::init_section(Problem& p) {
  advance();  // :init
  where_ = ":init";
  ground_only_ = true;
  std::vector<std::pair<Atom, std::size_t>> negated;  // atom, token of its predicate
  while (peek().kind == Kind::LParen) {
    advance();
    const Token& head = peek();
    if (at_symbol("not")) {
      advance();
      expect_open("the atom of 'not'");
      const std::size_t at = pos_;
      negated.emplace_back(atom_after_open(), at);
      expect_close("(not");
      continue;
    }
    if (at_symbol("=")) {
      fail(head, "numeric fluents ('=' in :init) are not supported (no :functions)");
    }
    if (head.kind == Kind::Symbol && is_connective(head.text)) {
      fail(head, "expected a ground atom in :init but found '" + head.str() + "'");
    }
    p.init.push_back(atom_after_open());
  }
  expect_close("(:init", "'(' to start an atom");
  for (const auto& [atom, token] : negated) {
    if (std::find(p.init.begin(), p.init.end(), atom) != p.init.end()) {
      std::string text = "(" + atom.predicate;
      for (const auto& arg : atom.args) text += " " + arg;
      fail(toks_[token], "atom " + text + ") is both true and false in :init");
    }
  }
  // Negated atoms are dropped: the initial state is closed-world.
  ground_only_ = false;
  where_.clear();
}

Problem Parser::problem(const Domain* domain) {
  domain_mode_ = false;
  headers_done_ = true;
  checks_types_ = checks_predicates_ = checks_names_ = domain != nullptr;
  if (domain) {
    for (const TypedName& t : domain->types) {
      types_.emplace(t.name, 0);
      type_parent_.emplace(t.name, t.type);
    }
    for (const PredicateSchema& ps : domain->predicates) {
      predicates_.emplace(ps.name, ps.parameters.size());
    }
    for (const TypedName& c : domain->constants) {
      constants_.insert(c.name);
      names_.insert(c.name);
    }
  }
  Problem p;
  expect_open("the problem '(define (problem NAME) ...)'");
  expect_symbol("define");
  expect_open("'(problem NAME)'");
  if (at_symbol("domain"))
    fail(peek(), "expected 'problem' but found 'domain' (this is a domain file)");
  expect_symbol("problem");
  p.name = expect_name("the problem name");
  expect_close("(problem");

  if (!at_section(":domain")) {
    if (peek().kind == Kind::LParen) {
      fail(peek(1), "expected ':domain' but found " + describe(peek(1)));
    }
    fail_expected("'(:domain NAME)'");
  }
  advance();
  advance();
  const Token& domain_token = peek();
  p.domain_name = expect_name("the domain name");
  if (domain && p.domain_name != domain->name) {
    fail(domain_token, "the problem is for domain '" + p.domain_name + "' but the domain is '" +
                           domain->name + "'");
  }
  expect_close("(:domain");

  if (at_section(":requirements")) {
    advance();
    requirements(nullptr);
  }
  if (at_section(":objects")) {
    advance();
    advance();
    std::unordered_set<std::string> objects;
    for (TypedItem& item : typed_list(false, "an object name", "(:objects")) {
      const std::string& n = item.name.name;
      if (constants_.count(n)) {
        fail(toks_[item.name_token], "object '" + n + "' is already a constant of the domain");
      }
      if (!objects.insert(n).second) {
        fail(toks_[item.name_token], "object '" + n + "' is declared twice");
      }
      if (item.type_token) check_type(item.type_token, item.name.type);
      names_.insert(n);
      p.objects.push_back(std::move(item.name));
    }
    expect_close("(:objects");
  }
  if (!at_section(":init")) {
    if (peek().kind == Kind::LParen && peek(1).kind == Kind::Symbol) {
      fail(peek(1),
           "expected ':init' (sections in order: :domain, :requirements, :objects, "
           ":init, :goal) but found " +
               describe(peek(1)));
    }
    fail_expected("'(:init ...)'");
  }
  advance();
  init_section(p);

  if (!at_section(":goal")) {
    if (peek().kind == Kind::LParen && peek(1).kind == Kind::Symbol) {
      fail(peek(1), "expected ':goal' but found " + describe(peek(1)));
    }
    fail_expected("'(:goal ...)'");
  }
  advance();
  advance();
  where_ = ":goal";
  scope_.clear();
  p.goal = condition(0);
  expect_close("(:goal");
  where_.clear();

  if (at_section(":metric")) fail(peek(1), "':metric' is not supported (no :action-costs)");
  if (at_section(":constraints")) fail(peek(1), "constraints (':constraints') are not supported");
  expect_close("(define");
  expect_end("problem");
  return p;
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw IoError("cannot open PDDL file '" + path.string() + "': " + std::strerror(errno));
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw IoError("cannot read PDDL file '" + path.string() + "'");
  return ss.str();
}

}  // namespace

Domain parse_domain(std::string_view text, const std::string& source_name) {
  return Parser(text, source_name).domain();
}

Problem parse_problem(std::string_view text, const std::string& source_name) {
  return Parser(text, source_name).problem(nullptr);
}

Problem parse_problem(std::string_view text, const Domain& domain, const std::string& source_name) {
  return Parser(text, source_name).problem(&domain);
}

Domain parse_domain_file(const std::filesystem::path& path) {
  return parse_domain(read_file(path), path.string());
}

Problem parse_problem_file(const std::filesystem::path& path) {
  return parse_problem(read_file(path), path.string());
}

Problem parse_problem_file(const std::filesystem::path& path, const Domain& domain) {
  return parse_problem(read_file(path), domain, path.string());
}

}  // namespace foon::pddl
