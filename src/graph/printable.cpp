// foon::printable() (see foon/printable.hpp).
#include "foon/printable.hpp"

namespace foon {
namespace {

void append_hex_byte(std::string& out, unsigned char byte) {
  static const char* const kHex = "0123456789abcdef";
  out += {'\\', 'x', kHex[byte >> 4], kHex[byte & 0xf]};
}

unsigned char byte_at(std::string_view text, std::size_t i) {
  return static_cast<unsigned char>(text[i]);
}

bool is_continuation(unsigned char byte) { return (byte & 0xc0) == 0x80; }

/// Length of the valid UTF-8 sequence of two or more bytes starting at text[i],
/// or 0 when there is none (RFC 3629: no overlong forms, no surrogates, at most
/// U+10FFFF).
std::size_t utf8_sequence_length(std::string_view text, std::size_t i) {
  const unsigned char lead = byte_at(text, i);
  std::size_t length = 0;
  unsigned char second_min = 0x80;
  unsigned char second_max = 0xbf;
  if (lead >= 0xc2 && lead <= 0xdf) {
    length = 2;
  } else if (lead >= 0xe0 && lead <= 0xef) {
    length = 3;
    if (lead == 0xe0) second_min = 0xa0;  // overlong
    if (lead == 0xed) second_max = 0x9f;  // surrogates
  } else if (lead >= 0xf0 && lead <= 0xf4) {
    length = 4;
    if (lead == 0xf0) second_min = 0x90;  // overlong
    if (lead == 0xf4) second_max = 0x8f;  // beyond U+10FFFF
  } else {
    return 0;
  }
  if (text.size() - i < length) return 0;
  if (byte_at(text, i + 1) < second_min || byte_at(text, i + 1) > second_max) return 0;
  for (std::size_t k = 2; k < length; ++k)
    if (!is_continuation(byte_at(text, i + k))) return 0;
  return length;
}

bool is_valid_utf8(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    if (byte_at(text, i) < 0x80) {
      ++i;
    } else if (const std::size_t length = utf8_sequence_length(text, i); length != 0) {
      i += length;
    } else {
      return false;
    }
  }
  return true;
}

/// printable() with the decision on UTF-8 made: `keep_utf8` false writes every
/// byte >= 0x80 as \xNN.
std::string escaped(std::string_view text, bool keep_utf8) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const unsigned char byte = byte_at(text, i);
    const std::size_t length = keep_utf8 && byte >= 0x80 ? utf8_sequence_length(text, i) : 0;
    // U+0080..U+009F (C1 controls) are 0xc2 0x80..0x9f.
    const bool c1_control = length == 2 && byte == 0xc2 && byte_at(text, i + 1) <= 0x9f;
    if (byte >= 0x20 && byte < 0x7f) {
      out += static_cast<char>(byte);
      ++i;
    } else if (byte == '\r' || byte == '\t' || byte == '\n') {
      out += byte == '\r' ? "\\r" : byte == '\t' ? "\\t" : "\\n";
      ++i;
    } else if (length != 0 && !c1_control) {
      out.append(text.substr(i, length));
      i += length;
    } else {
      append_hex_byte(out, byte);
      ++i;
    }
  }
  return out;
}

}  // namespace

std::string printable(std::string_view text) { return escaped(text, is_valid_utf8(text)); }

std::string printable(std::string_view text, std::size_t max_bytes) {
  if (text.size() <= max_bytes) return printable(text);
  std::size_t end = max_bytes;
  // A UTF-8 character is at most 4 bytes: back over at most 3 continuation bytes.
  for (int k = 0; k < 3 && end > 0 && is_continuation(byte_at(text, end)); ++k) --end;
  return escaped(text.substr(0, end), is_valid_utf8(text)) + "...";
}

}  // namespace foon
