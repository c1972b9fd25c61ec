# Compiles test/layering/include_one_header.cpp (syntax only) with the include
# directories of one layer (LAYER_INCLUDE_DIRS: the file cmake/FoonLayers.cmake
# writes, one directory a line) and FOON_LAYERING_HEADER=HEADER, and checks the
# outcome against EXPECT:
#   compiles  the compiler succeeds
#   fails     the compiler fails, and says that HEADER was not found
# Run with cmake -P; COMPILER, SOURCE, LAYER_INCLUDE_DIRS, HEADER, EXPECT.
foreach(var COMPILER SOURCE LAYER_INCLUDE_DIRS HEADER EXPECT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "check_layer_include.cmake: ${var} is not set")
  endif()
endforeach()
file(STRINGS "${LAYER_INCLUDE_DIRS}" _dirs)
set(_flags)
foreach(_dir IN LISTS _dirs)
  if(_dir)
    list(APPEND _flags "-I${_dir}")
  endif()
endforeach()
execute_process(
  COMMAND "${COMPILER}" -std=c++17 -fsyntax-only ${_flags} "-DFOON_LAYERING_HEADER=\"${HEADER}\"" "${SOURCE}"
  RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
string(REGEX REPLACE "[.+]" "\\\\\\0" _header_regex "${HEADER}")
if(EXPECT STREQUAL "compiles")
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "expected ${HEADER} to compile with these include directories, it did not:\n${_err}")
  endif()
  message(STATUS "${HEADER}: visible, compiles")
elseif(EXPECT STREQUAL "fails")
  if(_rc EQUAL 0)
    message(FATAL_ERROR "expected the include of ${HEADER} to fail (a header of a higher layer), "
                        "it compiled: the layer sees it")
  endif()
  if(NOT _err MATCHES "${_header_regex}: No such file or directory|'${_header_regex}' file not found")
    message(FATAL_ERROR "the compile failed, but not because ${HEADER} was not found:\n${_err}")
  endif()
  message(STATUS "${HEADER}: not visible, the include fails")
else()
  message(FATAL_ERROR "EXPECT must be compiles or fails, not '${EXPECT}'")
endif()
