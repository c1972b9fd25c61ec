# FOON_SANITIZE: sanitizers compiled into every target of the build.
#
#   -DFOON_SANITIZE=address,undefined    AddressSanitizer (with LeakSanitizer)
#                                        and UndefinedBehaviorSanitizer
#   -DFOON_SANITIZE= (or OFF)            none (the default)
#
# Accepted names: address, undefined (alone or together, comma-separated).
# Frame pointers are kept for readable stacks, and UBSan reports abort
# (-fno-sanitize-recover) so that a report fails the test that triggered it.
# Included from the top-level CMakeLists.txt before any target is defined: the
# flags are directory options and reach every library, tool, test and
# benchmark (and nothing outside this build, such as an installed consumer).
# The preset `asan` in CMakePresets.json sets this up in build-asan/; its
# test preset sets the runtime options (ASAN_OPTIONS, UBSAN_OPTIONS, the leak
# suppressions in cmake/lsan.supp, empty so far) and CXXFLAGS/LDFLAGS, so
# that the downstream project test/consumer builds against the sanitized
# libfoon with the same runtime.
set(FOON_SANITIZE "" CACHE STRING "Sanitizers for every target: empty/OFF or address,undefined")

set(_foon_sanitize "${FOON_SANITIZE}")
if(_foon_sanitize MATCHES "^([Oo][Ff][Ff]|[Nn][Oo]|0|[Ff][Aa][Ll][Ss][Ee])?$")
  set(_foon_sanitize "")
endif()

if(_foon_sanitize)
  string(REPLACE "," ";" _foon_sanitize_list "${_foon_sanitize}")
  foreach(_s IN LISTS _foon_sanitize_list)
    if(NOT _s MATCHES "^(address|undefined)$")
      message(FATAL_ERROR "FOON_SANITIZE: unknown sanitizer '${_s}' in '${FOON_SANITIZE}' "
                          "(accepted: address, undefined, comma-separated; empty or OFF for none)")
    endif()
  endforeach()
  list(REMOVE_DUPLICATES _foon_sanitize_list)
  list(JOIN _foon_sanitize_list "," _foon_sanitize)
  message(STATUS "Sanitizers: ${_foon_sanitize}")
  add_compile_options(-fsanitize=${_foon_sanitize} -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${_foon_sanitize})
  # Eigen's inline allocation functions are shared at run time between our
  # objects and libompl (built without sanitizers): under AddressSanitizer
  # Eigen would switch ours to its hand-made aligned allocation while
  # libompl's stay on malloc, and each would free the other's memory wrongly.
  # glibc's malloc on 64-bit already aligns to 16 bytes, as Eigen needs here.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  # GCC's -Wmaybe-uninitialized gives false positives on instrumented code
  # (GCC 12 in std::regex and std::function; its manual warns that sanitizers
  # may cause such warnings), which -Werror would turn into errors. The plain
  # build keeps the warning.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
  if("undefined" IN_LIST _foon_sanitize_list)
    add_compile_options(-fno-sanitize-recover=undefined)
    add_link_options(-fno-sanitize-recover=undefined)
  endif()
endif()
unset(_foon_sanitize)
unset(_foon_sanitize_list)
