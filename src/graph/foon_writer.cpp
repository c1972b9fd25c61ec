// Writer for the FOON text format: tabs, LF, `# Source:` lines first, each unit
// followed by `//`. Every value is checked against what the reader can read
// back unchanged; anything else throws foon::InputError (so read(write(g)) == g
// whenever write succeeds).
#include "foon/graph/foon_writer.hpp"

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <system_error>

#include "foon/error.hpp"
#include "foon/printable.hpp"

namespace foon {
namespace {

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

[[noreturn]] void cannot_write(const std::string& what, const std::string& why) {
  // `what` and `why` quote the value: show its tabs and line breaks as \t, \n.
  throw InputError("cannot write FOON: " + printable(what + " " + why));
}

void check_id(const std::string& what, const std::string& id) {
  if (id.empty()) cannot_write(what, "is empty (ids are the digits after O, S or M)");
  for (char c : id)
    if (c < '0' || c > '9') cannot_write(what, "'" + id + "' is not made of digits");
}

/// A tab-separated column: no tab or line break, no leading or trailing blanks.
void check_field(const std::string& what, const std::string& value, bool may_be_empty,
                 const char* forbidden = "") {
  if (value.empty()) {
    if (may_be_empty) return;
    cannot_write(what, "is empty");
  }
  if (is_blank(value.front()) || is_blank(value.back()))
    cannot_write(what, "'" + value + "' starts or ends with white space");
  for (char c : value) {
    if (c == '\t' || c == '\n') cannot_write(what, "'" + value + "' contains a tab or line break");
    for (const char* f = forbidden; *f != '\0'; ++f)
      if (c == *f) cannot_write(what, "'" + value + "' contains '" + std::string(1, c) + "'");
  }
}

void write_object(std::string& out, const ObjectNode& node, const UnitObject& appearance) {
  check_id("object id", node.type_id);
  check_field("object type", node.type, false);
  check_field("annotation of '" + node.type + "'", appearance.annotation, true);
  if (appearance.annotation == "!")
    cannot_write("annotation of '" + node.type + "'", "is '!' (the goal mark)");
  out += 'O';
  out += node.type_id;
  out += '\t';
  out += node.type;
  out += appearance.in_motion ? "\t1" : "\t0";
  if (!appearance.annotation.empty()) {
    out += '\t';
    out += appearance.annotation;
  }
  if (node.is_goal) out += "\t!";
  out += '\n';
  for (const ObjectState& state : node.states) {
    check_id("state id of '" + node.type + "'", state.id);
    check_field("state name of '" + node.type + "'", state.name, false);
    out += 'S';
    out += state.id;
    out += '\t';
    out += state.name;
    if (state.relative_object && state.ingredients)
      cannot_write("state '" + state.name + "' of '" + node.type + "'",
                   "has both a relative object and ingredients");
    if (state.relative_object) {
      check_field("relative object of '" + node.type + "'", *state.relative_object, true, "]");
      out += "\t[";
      out += *state.relative_object;
      out += ']';
    } else if (state.ingredients) {
      out += "\t{";
      bool first = true;
      for (const std::string& ingredient : *state.ingredients) {
        check_field("ingredient of '" + node.type + "'", ingredient, false, ",}");
        if (!first) out += ',';
        out += ingredient;
        first = false;
      }
      out += '}';
    }
    out += '\n';
  }
}

const ObjectNode& node_of(const FoonGraph& graph, NodeIndex index) {
  if (index >= graph.objects().size())
    cannot_write("unit", "refers to node " + std::to_string(index) + ", which does not exist");
  return graph.objects()[index];
}

}  // namespace

std::string write_foon_unit(const FoonGraph& graph, const FunctionalUnit& unit) {
  if (unit.inputs.empty()) cannot_write("unit '" + unit.motion.type + "'", "has no input object");
  if (unit.outputs.empty()) cannot_write("unit '" + unit.motion.type + "'", "has no output object");
  std::string out;
  for (const UnitObject& in : unit.inputs) write_object(out, node_of(graph, in.node), in);
  check_id("motion id", unit.motion.type_id);
  check_field("motion type", unit.motion.type, false);
  out += 'M';
  out += unit.motion.type_id;
  out += '\t';
  out += unit.motion.type;
  for (const std::string& t : unit.motion.time) {
    check_field("time of motion '" + unit.motion.type + "'", t, false);
    out += '\t';
    out += t;
  }
  out += '\n';
  for (const UnitObject& o : unit.outputs) write_object(out, node_of(graph, o.node), o);
  out += "//\n";
  return out;
}

std::string write_foon_string(const FoonGraph& graph) {
  std::string out;
  for (const std::string& source : graph.sources()) {
    if (source.empty() || is_blank(source.front()) || is_blank(source.back()) ||
        source.find('\n') != std::string::npos)
      cannot_write("source", "'" + source + "' is empty, has a line break or outer white space");
    out += "# Source:\t";
    out += source;
    out += '\n';
  }
  for (const FunctionalUnit& unit : graph.units()) out += write_foon_unit(graph, unit);
  return out;
}

void write_file_atomically(const std::filesystem::path& path, std::string_view text) {
  namespace fs = std::filesystem;
  static std::atomic<unsigned> counter{0};
  std::random_device rd;
  const auto stamp =
      static_cast<unsigned long long>(std::chrono::steady_clock::now().time_since_epoch().count());
  char suffix[96];
  std::snprintf(suffix, sizeof suffix, ".tmp-%08x-%llx-%u", rd(), stamp, counter++);
  if (path.filename().empty()) throw IoError("cannot write " + path.string() + ": not a file name");
  fs::path temp = path;
  temp.replace_filename("." + path.filename().string() + suffix);

  std::error_code ec;
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) {
      const int error = errno;
      throw IoError("cannot write " + path.string() + ": cannot create " + temp.string() + ": " +
                    std::strerror(error));
    }
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.close();
    if (!out) {
      fs::remove(temp, ec);
      throw IoError("cannot write " + path.string() + ": write error");
    }
  }
  fs::rename(temp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temp, ignored);
    throw IoError("cannot write " + path.string() + ": " + ec.message());
  }
}

void write_foon_file(const FoonGraph& graph, const std::filesystem::path& path) {
  write_file_atomically(path, write_foon_string(graph));
}

}  // namespace foon
