# Turns a text file into a C++ header holding it as one raw string literal:
#   cmake -DINPUT=FILE -DOUTPUT=HEADER -DNAME=IDENTIFIER -P embed_text.cmake
# The header declares `inline constexpr char foon_exec::embedded::IDENTIFIER[]`.
# The raw string's delimiter is "embed", or "embed1", "embed2", ... when the
# text holds )embed" (a raw string cannot end early). The header is rewritten
# only when its text changes (nothing that includes it is rebuilt otherwise).
if(NOT DEFINED INPUT OR NOT DEFINED OUTPUT OR NOT DEFINED NAME)
  message(FATAL_ERROR "embed_text.cmake: give -DINPUT=FILE -DOUTPUT=HEADER -DNAME=IDENTIFIER")
endif()
file(READ "${INPUT}" text)
set(delimiter "embed")
set(attempt 0)
string(FIND "${text}" ")${delimiter}\"" clash)
while(NOT clash EQUAL -1)
  math(EXPR attempt "${attempt} + 1")
  set(delimiter "embed${attempt}")
  string(FIND "${text}" ")${delimiter}\"" clash)
endwhile()
get_filename_component(source_name "${INPUT}" NAME)
set(header "// Generated from ${source_name} by embed_text.cmake at build time: edit ${source_name}.
#pragma once

namespace foon_exec::embedded {

inline constexpr char ${NAME}[] = R\"${delimiter}(${text})${delimiter}\";

}  // namespace foon_exec::embedded
")
set(old_header "")
if(EXISTS "${OUTPUT}")
  file(READ "${OUTPUT}" old_header)
endif()
if(NOT old_header STREQUAL header)
  file(WRITE "${OUTPUT}" "${header}")
endif()
