// foon::printable(): text taken from an input (a FOON type, a scene name, a
// YAML scalar) made safe to quote in a message.
//
// A message quotes what the user wrote; a carriage return, escape sequence or
// stray byte in it would otherwise be printed raw and rewrite the terminal line
// or hide the rest of the message. Every place that puts input text into a
// message (foon lint findings, reader, writer and scene errors) passes it
// through printable().
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace foon {

/// `text` with the characters a terminal acts on written out:
///  * '\r', '\t', '\n' as the two characters \r, \t, \n;
///  * other C0 controls (0x00..0x1f), DEL (0x7f) and the C1 controls
///    (U+0080..U+009F, each UTF-8 byte) as \xNN (two lower-case hex digits);
///  * bytes that are not part of a valid UTF-8 sequence as \xNN, and every
///    byte >= 0x80 so when `text` as a whole is not valid UTF-8 (binary data,
///    another encoding: a sequence that looks valid there is no character).
/// Printable ASCII and valid UTF-8 (other than C1) are kept as they are, and so
/// is a backslash: printable(printable(s)) == printable(s), so text escaped
/// twice (a finding built from an error message) reads the same. Never throws
/// except std::bad_alloc.
std::string printable(std::string_view text);

/// printable() of the first `max_bytes` bytes of `text`, shortened back to the
/// start of a UTF-8 character, followed by "..." when that is not all of it
/// (a binary file read as text is one long value). Whether `text` is UTF-8 is
/// decided on all of it.
std::string printable(std::string_view text, std::size_t max_bytes);

}  // namespace foon
