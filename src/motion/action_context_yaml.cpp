// Action-context libraries as YAML (foon/motion/action_context.hpp): lossless
// save (17 significant digits) and strict load (every problem a ParseError
// naming the file, the line and what was expected).
#include <unistd.h>

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>

#include "foon/error.hpp"
#include "foon/motion/action_context.hpp"

namespace foon {
namespace {

constexpr const char* kFormat = "foon-action-contexts";
constexpr long long kVersion = 1;

// ---- reading ----------------------------------------------------------------

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }

  [[noreturn]] void fail(const YAML::Mark& mark, const std::string& message) const {
    const bool known = !mark.is_null() && mark.line >= 0;
    throw ParseError(file_, known ? static_cast<std::size_t>(mark.line) + 1 : 0,
                     known && mark.column >= 0 ? static_cast<std::size_t>(mark.column) + 1 : 0,
                     message);
  }
  [[noreturn]] void fail(const YAML::Node& node, const std::string& where,
                         const std::string& message) const {
    fail(node.Mark(), where + ": " + message);
  }

  /// A map with exactly `keys` (no others, none missing, no duplicates).
  std::map<std::string, YAML::Node> map(const YAML::Node& node, const std::string& where,
                                        std::initializer_list<const char*> keys) const {
    std::string key_list;
    for (const char* key : keys) key_list += std::string(key_list.empty() ? "" : ", ") + key;
    if (!node.IsMap()) fail(node, where, "expected a map with keys " + key_list + kind(node));
    std::map<std::string, YAML::Node> entries;
    for (const auto& entry : node) {
      const YAML::Node& key = entry.first;
      if (!key.IsScalar()) fail(key, where, "expected a plain key, one of " + key_list);
      const std::string& name = key.Scalar();
      bool known = false;
      for (const char* k : keys) known = known || name == k;
      if (!known) fail(key, where, "unknown key '" + name + "' (expected " + key_list + ")");
      if (!entries.emplace(name, entry.second).second) {
        fail(key, where, "duplicate key '" + name + "'");
      }
    }
    for (const char* k : keys) {
      if (!entries.count(k)) fail(node, where, std::string("missing key '") + k + "'");
    }
    return entries;
  }

  std::string text(const YAML::Node& node, const std::string& where) const {
    if (!node.IsScalar()) fail(node, where, "expected a string" + kind(node));
    return node.Scalar();
  }

  double real(const YAML::Node& node, const std::string& where) const {
    if (!node.IsScalar()) fail(node, where, "expected a number" + kind(node));
    const std::string& s = node.Scalar();
    if (s == ".nan" || s == ".NaN" || s == ".NAN") return std::numeric_limits<double>::quiet_NaN();
    const bool negative = !s.empty() && s[0] == '-';
    const std::string unsigned_text =
        (!s.empty() && (s[0] == '-' || s[0] == '+')) ? s.substr(1) : s;
    if (unsigned_text == ".inf" || unsigned_text == ".Inf" || unsigned_text == ".INF") {
      return negative ? -std::numeric_limits<double>::infinity()
                      : std::numeric_limits<double>::infinity();
    }
    const char* begin = s.data() + ((!s.empty() && s[0] == '+') ? 1 : 0);
    const char* end = s.data() + s.size();
    double value = 0.0;
    const auto result = std::from_chars(begin, end, value);
    if (begin == end || result.ec != std::errc() || result.ptr != end) {
      fail(node, where, "expected a number, got '" + s + "'");
    }
    return value;
  }

  long long integer(const YAML::Node& node, const std::string& where) const {
    if (!node.IsScalar()) fail(node, where, "expected an integer" + kind(node));
    const std::string& s = node.Scalar();
    const char* begin = s.data() + ((!s.empty() && s[0] == '+') ? 1 : 0);
    const char* end = s.data() + s.size();
    long long value = 0;
    const auto result = std::from_chars(begin, end, value);
    if (begin == end || result.ec != std::errc() || result.ptr != end) {
      fail(node, where, "expected an integer, got '" + s + "'");
    }
    return value;
  }

  std::size_t count(const YAML::Node& node, const std::string& where) const {
    const long long value = integer(node, where);
    if (value < 0) fail(node, where, "expected a non-negative integer");
    return static_cast<std::size_t>(value);
  }

  const YAML::Node& sequence(const YAML::Node& node, const std::string& where,
                             const std::string& of) const {
    if (!node.IsSequence()) fail(node, where, "expected a list of " + of + kind(node));
    return node;
  }

  Eigen::VectorXd vector(const YAML::Node& node, const std::string& where) const {
    sequence(node, where, "numbers");
    Eigen::VectorXd v(static_cast<Eigen::Index>(node.size()));
    for (std::size_t i = 0; i < node.size(); ++i) {
      v[static_cast<Eigen::Index>(i)] = real(node[i], where + "[" + std::to_string(i) + "]");
    }
    return v;
  }

  Eigen::Vector3d vector3(const YAML::Node& node, const std::string& where) const {
    const Eigen::VectorXd v = vector(node, where);
    if (v.size() != 3) {
      fail(node, where, "expected 3 numbers [x, y, z], got " + std::to_string(v.size()));
    }
    return v;
  }

  Eigen::Quaterniond quaternion(const YAML::Node& node, const std::string& where) const {
    const Eigen::VectorXd v = vector(node, where);
    if (v.size() != 4) {
      fail(node, where,
           "expected a quaternion [w, x, y, z], got " + std::to_string(v.size()) + " numbers");
    }
    return Eigen::Quaterniond(v[0], v[1], v[2], v[3]);
  }

  /// A list of rows, every row the same length.
  Eigen::MatrixXd matrix(const YAML::Node& node, const std::string& where) const {
    sequence(node, where, "rows (lists of numbers)");
    const Eigen::Index rows = static_cast<Eigen::Index>(node.size());
    Eigen::MatrixXd m;
    for (Eigen::Index r = 0; r < rows; ++r) {
      const std::string row_where = where + "[" + std::to_string(r) + "]";
      const YAML::Node row = node[static_cast<std::size_t>(r)];
      const Eigen::VectorXd v = vector(row, row_where);
      if (r == 0) {
        m.resize(rows, v.size());
      } else if (v.size() != m.cols()) {
        fail(row, row_where,
             "expected a row of " + std::to_string(m.cols()) + " numbers like the first row, got " +
                 std::to_string(v.size()));
      }
      m.row(r) = v.transpose();
    }
    return m;
  }

  pddl::PlanStep step(const YAML::Node& node, const std::string& where) const {
    const std::string s = text(node, where);
    static const std::string kExpected = "expected a plan step \"(action arg...)\"";
    if (s.find_first_of("\n;") != std::string::npos) {
      fail(node, where, kExpected + ", got '" + s + "'");
    }
    pddl::Plan plan;
    try {
      plan = pddl::parse_sas_plan(s, file_);
    } catch (const ParseError& e) {
      fail(node, where, kExpected + ", got '" + s + "': " + e.message());
    }
    if (plan.steps.size() != 1) fail(node, where, kExpected + ", got '" + s + "'");
    return plan.steps.front();
  }

  std::optional<pddl::PlanStep> optional_step(const YAML::Node& node,
                                              const std::string& where) const {
    if (node.IsNull()) return std::nullopt;
    return step(node, where);
  }

  ActionSignature signature(const YAML::Node& node, const std::string& where) const {
    auto m = map(node, where, {"name", "classes", "offset"});
    ActionSignature s;
    s.name = text(m["name"], where + ".name");
    const YAML::Node& classes = sequence(m["classes"], where + ".classes", "strings");
    for (std::size_t i = 0; i < classes.size(); ++i) {
      s.classes.push_back(text(classes[i], where + ".classes[" + std::to_string(i) + "]"));
    }
    const YAML::Node& offset = m["offset"];
    if (!offset.IsNull()) {
      const std::string ow = where + ".offset";
      sequence(offset, ow, "two integers [d_row, d_col]");
      if (offset.size() != 2) {
        fail(offset, ow,
             "expected [d_row, d_col] or null, got " + std::to_string(offset.size()) + " entries");
      }
      GridCell cell;
      cell.row = to_int(offset[0], ow + "[0]");
      cell.col = to_int(offset[1], ow + "[1]");
      s.offset = cell;
    }
    return s;
  }

  std::optional<ActionSignature> optional_signature(const YAML::Node& node,
                                                    const std::string& where) const {
    if (node.IsNull()) return std::nullopt;
    return signature(node, where);
  }

  DmpGains gains(const YAML::Node& node, const std::string& where) const {
    auto m = map(node, where, {"alpha_z", "beta_z", "alpha_x"});
    DmpGains g;
    g.alpha_z = real(m["alpha_z"], where + ".alpha_z");
    g.beta_z = real(m["beta_z"], where + ".beta_z");
    g.alpha_x = real(m["alpha_x"], where + ".alpha_x");
    return g;
  }

  /// `m` is rows x n, or empty when n is 0.
  void check_weights(const YAML::Node& node, const std::string& where, const Eigen::MatrixXd& m,
                     Eigen::Index rows, Eigen::Index n, const std::string& n_of) const {
    if (m.rows() == rows && m.cols() == n) return;
    if (n == 0 && m.rows() == 0) return;
    fail(node, where,
         "expected " + std::to_string(rows) + " rows of " + std::to_string(n) + " weights (" +
             n_of + "), got " + std::to_string(m.rows()) + " x " + std::to_string(m.cols()));
  }

  CartesianDmpParameters cartesian(const YAML::Node& node, const std::string& where) const {
    auto m =
        map(node, where,
            {"gains", "duration_s", "centres", "widths", "position_weights", "orientation_weights",
             "start_position_m", "goal_position_m", "start_orientation", "goal_orientation"});
    CartesianDmpParameters p;
    p.gains = gains(m["gains"], where + ".gains");
    p.duration_s = real(m["duration_s"], where + ".duration_s");
    p.centres = vector(m["centres"], where + ".centres");
    p.widths = vector(m["widths"], where + ".widths");
    const Eigen::Index n = p.centres.size();
    if (p.widths.size() != n) {
      fail(m["widths"], where + ".widths",
           "expected " + std::to_string(n) + " widths (one per centre), got " +
               std::to_string(p.widths.size()));
    }
    const std::string n_of = "one per centre";
    p.position_weights = matrix(m["position_weights"], where + ".position_weights");
    check_weights(m["position_weights"], where + ".position_weights", p.position_weights, 3, n,
                  n_of);
    p.orientation_weights = matrix(m["orientation_weights"], where + ".orientation_weights");
    check_weights(m["orientation_weights"], where + ".orientation_weights", p.orientation_weights,
                  3, n, n_of);
    p.start_position_m = vector3(m["start_position_m"], where + ".start_position_m");
    p.goal_position_m = vector3(m["goal_position_m"], where + ".goal_position_m");
    p.start_orientation = quaternion(m["start_orientation"], where + ".start_orientation");
    p.goal_orientation = quaternion(m["goal_orientation"], where + ".goal_orientation");
    return p;
  }

  RhythmicDmpParameters rhythmic(const YAML::Node& node, const std::string& where) const {
    auto m = map(node, where, {"gains", "period_s", "width", "centres", "weights", "anchor"});
    RhythmicDmpParameters p;
    p.gains = gains(m["gains"], where + ".gains");
    p.period_s = real(m["period_s"], where + ".period_s");
    p.width = real(m["width"], where + ".width");
    p.centres = vector(m["centres"], where + ".centres");
    p.anchor = vector(m["anchor"], where + ".anchor");
    p.weights = matrix(m["weights"], where + ".weights");
    check_weights(m["weights"], where + ".weights", p.weights, p.anchor.size(), p.centres.size(),
                  "one row per anchor dimension, one column per centre");
    return p;
  }

  SkillSegment segment(const YAML::Node& node, const std::string& where) const {
    auto m = map(node, where, {"label", "gripper_after", "hold_s", "dmp"});
    SkillSegment s;
    s.label = text(m["label"], where + ".label");
    const std::string gripper = text(m["gripper_after"], where + ".gripper_after");
    const std::optional<GripperCommand> command = gripper_command_from_string(gripper);
    if (!command) {
      fail(m["gripper_after"], where + ".gripper_after",
           "unknown gripper command '" + gripper + "' (expected none, open or close)");
    }
    s.gripper_after = *command;
    s.hold_s = real(m["hold_s"], where + ".hold_s");
    s.dmp = cartesian(m["dmp"], where + ".dmp");
    return s;
  }

  ActionContext context(const YAML::Node& node, const std::string& where) const {
    auto m = map(node, where,
                 {"previous", "current", "next", "signature", "target", "segments", "rhythm"});
    ActionContext c;
    c.previous = optional_step(m["previous"], where + ".previous");
    c.current = step(m["current"], where + ".current");
    c.next = optional_step(m["next"], where + ".next");
    {
      const std::string sw = where + ".signature";
      auto s = map(m["signature"], sw, {"previous", "current", "next"});
      c.signature.previous = optional_signature(s["previous"], sw + ".previous");
      c.signature.current = signature(s["current"], sw + ".current");
      c.signature.next = optional_signature(s["next"], sw + ".next");
    }
    c.target = text(m["target"], where + ".target");
    const YAML::Node& segments = sequence(m["segments"], where + ".segments", "segments");
    for (std::size_t i = 0; i < segments.size(); ++i) {
      c.segments.push_back(segment(segments[i], where + ".segments[" + std::to_string(i) + "]"));
    }
    const YAML::Node& rhythm = m["rhythm"];
    if (!rhythm.IsNull()) {
      const std::string rw = where + ".rhythm";
      auto r = map(rhythm, rw, {"after_segment", "duration_s", "dmp"});
      RhythmicSegment segment;
      segment.after_segment = count(r["after_segment"], rw + ".after_segment");
      if (segment.after_segment >= c.segments.size()) {
        fail(r["after_segment"], rw + ".after_segment",
             "expected the index of one of the " + std::to_string(c.segments.size()) +
                 " segments, got " + std::to_string(segment.after_segment));
      }
      segment.duration_s = real(r["duration_s"], rw + ".duration_s");
      segment.dmp = rhythmic(r["dmp"], rw + ".dmp");
      c.rhythm = std::move(segment);
    }
    return c;
  }

 private:
  int to_int(const YAML::Node& node, const std::string& where) const {
    const long long v = integer(node, where);
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
      fail(node, where, "integer out of range");
    }
    return static_cast<int>(v);
  }

  static std::string kind(const YAML::Node& node) {
    if (node.IsNull()) return ", got null";
    if (node.IsScalar()) return ", got '" + node.Scalar() + "'";
    if (node.IsSequence()) return ", got a list";
    if (node.IsMap()) return ", got a map";
    return "";
  }

  std::string file_;
};

// ---- writing ------------------------------------------------------------------

void emit_string(YAML::Emitter& out, const std::string& s) { out << YAML::DoubleQuoted << s; }

void emit_vector(YAML::Emitter& out, const Eigen::VectorXd& v) {
  out << YAML::Flow << YAML::BeginSeq;
  for (Eigen::Index i = 0; i < v.size(); ++i) out << v[i];
  out << YAML::EndSeq;
}

void emit_quaternion(YAML::Emitter& out, const Eigen::Quaterniond& q) {
  out << YAML::Flow << YAML::BeginSeq << q.w() << q.x() << q.y() << q.z() << YAML::EndSeq;
}

void emit_matrix(YAML::Emitter& out, const Eigen::MatrixXd& m) {
  out << YAML::BeginSeq;
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    out << YAML::Flow << YAML::BeginSeq;
    for (Eigen::Index c = 0; c < m.cols(); ++c) out << m(r, c);
    out << YAML::EndSeq;
  }
  out << YAML::EndSeq;
}

void emit_step(YAML::Emitter& out, const std::optional<pddl::PlanStep>& step) {
  if (step) {
    emit_string(out, step->text());
  } else {
    out << YAML::Null;
  }
}

void emit_signature(YAML::Emitter& out, const std::optional<ActionSignature>& s) {
  if (!s) {
    out << YAML::Null;
    return;
  }
  out << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value;
  emit_string(out, s->name);
  out << YAML::Key << "classes" << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const std::string& c : s->classes) emit_string(out, c);
  out << YAML::EndSeq;
  out << YAML::Key << "offset" << YAML::Value;
  if (s->offset) {
    out << YAML::Flow << YAML::BeginSeq << s->offset->row << s->offset->col << YAML::EndSeq;
  } else {
    out << YAML::Null;
  }
  out << YAML::EndMap;
}

void emit_gains(YAML::Emitter& out, const DmpGains& g) {
  out << YAML::Flow << YAML::BeginMap << YAML::Key << "alpha_z" << YAML::Value << g.alpha_z
      << YAML::Key << "beta_z" << YAML::Value << g.beta_z << YAML::Key << "alpha_x" << YAML::Value
      << g.alpha_x << YAML::EndMap;
}

void emit_cartesian(YAML::Emitter& out, const CartesianDmpParameters& p) {
  out << YAML::BeginMap;
  out << YAML::Key << "gains" << YAML::Value;
  emit_gains(out, p.gains);
  out << YAML::Key << "duration_s" << YAML::Value << p.duration_s;
  out << YAML::Key << "centres" << YAML::Value;
  emit_vector(out, p.centres);
  out << YAML::Key << "widths" << YAML::Value;
  emit_vector(out, p.widths);
  out << YAML::Key << "position_weights" << YAML::Value;
  emit_matrix(out, p.position_weights);
  out << YAML::Key << "orientation_weights" << YAML::Value;
  emit_matrix(out, p.orientation_weights);
  out << YAML::Key << "start_position_m" << YAML::Value;
  emit_vector(out, p.start_position_m);
  out << YAML::Key << "goal_position_m" << YAML::Value;
  emit_vector(out, p.goal_position_m);
  out << YAML::Key << "start_orientation" << YAML::Value;
  emit_quaternion(out, p.start_orientation);
  out << YAML::Key << "goal_orientation" << YAML::Value;
  emit_quaternion(out, p.goal_orientation);
  out << YAML::EndMap;
}

void emit_rhythmic(YAML::Emitter& out, const RhythmicDmpParameters& p) {
  out << YAML::BeginMap;
  out << YAML::Key << "gains" << YAML::Value;
  emit_gains(out, p.gains);
  out << YAML::Key << "period_s" << YAML::Value << p.period_s;
  out << YAML::Key << "width" << YAML::Value << p.width;
  out << YAML::Key << "centres" << YAML::Value;
  emit_vector(out, p.centres);
  out << YAML::Key << "weights" << YAML::Value;
  emit_matrix(out, p.weights);
  out << YAML::Key << "anchor" << YAML::Value;
  emit_vector(out, p.anchor);
  out << YAML::EndMap;
}

void emit_context(YAML::Emitter& out, const ActionContext& c) {
  out << YAML::BeginMap;
  out << YAML::Key << "previous" << YAML::Value;
  emit_step(out, c.previous);
  out << YAML::Key << "current" << YAML::Value;
  emit_step(out, c.current);
  out << YAML::Key << "next" << YAML::Value;
  emit_step(out, c.next);
  out << YAML::Key << "signature" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "previous" << YAML::Value;
  emit_signature(out, c.signature.previous);
  out << YAML::Key << "current" << YAML::Value;
  emit_signature(out, c.signature.current);
  out << YAML::Key << "next" << YAML::Value;
  emit_signature(out, c.signature.next);
  out << YAML::EndMap;
  out << YAML::Key << "target" << YAML::Value;
  emit_string(out, c.target);
  out << YAML::Key << "segments" << YAML::Value << YAML::BeginSeq;
  for (const SkillSegment& s : c.segments) {
    out << YAML::BeginMap;
    out << YAML::Key << "label" << YAML::Value;
    emit_string(out, s.label);
    out << YAML::Key << "gripper_after" << YAML::Value << to_string(s.gripper_after);
    out << YAML::Key << "hold_s" << YAML::Value << s.hold_s;
    out << YAML::Key << "dmp" << YAML::Value;
    emit_cartesian(out, s.dmp);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "rhythm" << YAML::Value;
  if (c.rhythm) {
    out << YAML::BeginMap;
    out << YAML::Key << "after_segment" << YAML::Value
        << static_cast<unsigned long long>(c.rhythm->after_segment);
    out << YAML::Key << "duration_s" << YAML::Value << c.rhythm->duration_s;
    out << YAML::Key << "dmp" << YAML::Value;
    emit_rhythmic(out, c.rhythm->dmp);
    out << YAML::EndMap;
  } else {
    out << YAML::Null;
  }
  out << YAML::EndMap;
}

std::string io_message(const std::string& what, const std::filesystem::path& file,
                       const std::string& why) {
  return what + " '" + file.string() + "': " + why;
}

}  // namespace

ActionContextLibrary ActionContextLibrary::load(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) {
    throw IoError(io_message("cannot read action contexts", file, "is a directory"));
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    throw IoError(io_message("cannot read action contexts", file, std::strerror(errno)));
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw IoError(io_message("cannot read action contexts", file, "read error"));
  const std::string text = buffer.str();

  const Reader reader(name);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    reader.fail(e.mark, "not valid YAML: " + e.msg);
  }
  if (!root.IsMap()) {
    YAML::Mark mark = root.Mark();
    if (mark.is_null()) mark.line = 0, mark.column = 0, mark.pos = 0;  // empty file
    reader.fail(mark,
                std::string("expected a map with format: ") + kFormat + ", version and contexts");
  }

  ActionContextLibrary library;
  try {
    auto top = reader.map(root, "file", {"format", "version", "contexts"});
    const std::string format = reader.text(top["format"], "format");
    if (format != kFormat) {
      reader.fail(top["format"], "format",
                  std::string("expected '") + kFormat + "', got '" + format + "'");
    }
    const long long version = reader.integer(top["version"], "version");
    if (version != kVersion) {
      reader.fail(top["version"], "version",
                  "unsupported version " + std::to_string(version) + " (expected " +
                      std::to_string(kVersion) + ")");
    }
    const YAML::Node& contexts = reader.sequence(top["contexts"], "contexts", "action contexts");
    for (std::size_t i = 0; i < contexts.size(); ++i) {
      library.add(reader.context(contexts[i], "contexts[" + std::to_string(i) + "]"));
    }
  } catch (const YAML::Exception& e) {
    reader.fail(e.mark, e.msg);
  }
  return library;
}

void ActionContextLibrary::save(const std::filesystem::path& file) const {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out.SetIndent(2);
  out << YAML::Comment("foon action contexts (data/action_contexts/README.md)");
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << kFormat;
  out << YAML::Key << "version" << YAML::Value << kVersion;
  out << YAML::Key << "contexts" << YAML::Value << YAML::BeginSeq;
  for (const ActionContext& context : contexts_) emit_context(out, context);
  out << YAML::EndSeq;
  out << YAML::EndMap;
  if (!out.good()) {
    throw IoError(io_message("cannot write action contexts", file, out.GetLastError()));
  }
  std::string text = out.c_str();
  text += '\n';

  std::error_code ec;
  if (file.has_parent_path()) {
    std::filesystem::create_directories(file.parent_path(), ec);
    if (ec) throw IoError(io_message("cannot create the folder of", file, ec.message()));
  }
  std::filesystem::path temporary = file;
  temporary += ".tmp-" + std::to_string(static_cast<long long>(::getpid()));
  {
    std::ofstream os(temporary, std::ios::binary | std::ios::trunc);
    if (!os) {
      const std::string why = std::strerror(errno);
      std::filesystem::remove(temporary, ec);
      throw IoError(io_message("cannot write action contexts", file, why));
    }
    os.write(text.data(), static_cast<std::streamsize>(text.size()));
    os.close();
    if (!os) {
      std::filesystem::remove(temporary, ec);
      throw IoError(io_message("cannot write action contexts", file, "write error"));
    }
  }
  std::filesystem::rename(temporary, file, ec);
  if (ec) {
    const std::string why = ec.message();
    std::filesystem::remove(temporary, ec);
    throw IoError(io_message("cannot write action contexts", file, why));
  }
}

}  // namespace foon
