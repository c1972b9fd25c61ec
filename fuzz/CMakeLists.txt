# libFuzzer targets (clang only), built when FOON_FUZZ is ON:
#
#   foon_pddl_parser_fuzz   PDDL parser, writer round trip, grounder, SAS writer
#   foon_foon_reader_fuzz   FOON text reader (strict, lenient), writer round trip, linter
#   foon_sas_plan_fuzz      sas_plan reader, plan validator
#   foon_scene_loader_fuzz  scene YAML loader, scene randomization (needs Eigen3, yaml-cpp)
#
# Each is built with ASan + UBSan (-fno-sanitize-recover) and the library
# sources it exercises compiled in with coverage instrumentation. A finding is
# a crash, a sanitizer report, a leak, a time-out, an exception other than the
# documented foon::Error subclass, or a failed check of fuzz/*_checks.hpp.
#
# From the project (the top-level CMakeLists.txt has `add_subdirectory(fuzz)`):
#   CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DFOON_FUZZ=ON
# or on its own (needs Eigen3 and yaml-cpp only for the scene target):
#   cmake -S fuzz -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++
# then, for TARGET in pddl_parser foon_reader sas_plan scene_loader (corpus
# and dictionary: pddl, foon, sas_plan, scene):
#   cmake --build build-fuzz --target foon_foon_reader_fuzz
#   mkdir -p build-fuzz/corpus-foon
#   build-fuzz/bin/foon_foon_reader_fuzz -dict=fuzz/foon.dict -max_total_time=300 \
#       -timeout=10 -rss_limit_mb=2048 build-fuzz/corpus-foon fuzz/corpus/foon
# (the first directory collects new inputs, the second is the seed corpus;
# fuzz/run_fuzzers.sh runs them all for a fixed time, as CI does).
# Findings become regression inputs beside the tests that run the same
# checks: test/data/pddl/fuzz/ (test/pddl/fuzz_regression_test.cpp),
# test/data/graph/fuzz/ (test/graph/foon_fuzz_regression_test.cpp),
# test/data/pddl/plan_fuzz/ (test/pddl/plan_fuzz_regression_test.cpp),
# test/data/sim/fuzz/ (test/scene/scene_fuzz_regression_test.cpp).
cmake_minimum_required(VERSION 3.22)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  project(foon_fuzz LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
  set(FOON_FUZZ ON)
  get_filename_component(_foon_root "${CMAKE_CURRENT_SOURCE_DIR}/.." ABSOLUTE)
else()
  option(FOON_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)
  set(_foon_root "${PROJECT_SOURCE_DIR}")
endif()

if(NOT FOON_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "FOON_FUZZ=ON needs clang for libFuzzer: configure with -DCMAKE_CXX_COMPILER=clang++ "
                      "(compiler found: ${CMAKE_CXX_COMPILER_ID})")
endif()

# Compile flags of the library sources (instrumented, no main) and of the
# targets (linked with libFuzzer's main).
set(_foon_fuzz_lib_flags -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g -O1)
set(_foon_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
if(BUILD_TESTING)
  enable_testing()
  set(_foon_fuzz_tests ON)
endif()

# foon_add_fuzz_library(NAME SOURCES...): library sources compiled once with
# coverage instrumentation and the sanitizers, shared by the targets.
function(foon_add_fuzz_library name)
  add_library(${name} OBJECT ${ARGN})
  target_include_directories(${name} PRIVATE "${_foon_root}/include" "${_foon_root}/src")
  target_compile_options(${name} PRIVATE ${_foon_fuzz_lib_flags})
endfunction()

# foon_add_fuzzer(NAME CORPUS LIBRARIES...): the target foon_<NAME>_fuzz from
# fuzz/<NAME>_fuzz.cpp and the object LIBRARIES, and (with tests) a ctest test
# fuzz.<NAME>_corpus that runs it once over fuzz/corpus/<CORPUS> (-runs=0:
# every seed input goes through the checks, nothing new is generated).
function(foon_add_fuzzer name corpus)
  set(_target foon_${name}_fuzz)
  set(_objects)
  foreach(_lib IN LISTS ARGN)
    list(APPEND _objects $<TARGET_OBJECTS:${_lib}>)
  endforeach()
  add_executable(${_target} ${name}_fuzz.cpp ${_objects})
  target_include_directories(${_target} PRIVATE "${_foon_root}/include" "${_foon_root}/src")
  target_compile_options(${_target} PRIVATE ${_foon_fuzz_flags} -g -O1 -Wall -Wextra -Wpedantic)
  target_link_options(${_target} PRIVATE ${_foon_fuzz_flags})
  set_target_properties(${_target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  if(_foon_fuzz_tests)
    add_test(NAME fuzz.${name}_corpus
             COMMAND ${_target} -runs=0 "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${corpus}")
  endif()
endfunction()

# The PDDL layer depends on nothing but the standard library, the graph layer
# likewise.
file(GLOB _foon_pddl_sources CONFIGURE_DEPENDS "${_foon_root}/src/pddl/*.cpp")
file(GLOB _foon_graph_sources CONFIGURE_DEPENDS "${_foon_root}/src/graph/*.cpp")
foon_add_fuzz_library(foon_fuzz_pddl ${_foon_pddl_sources})
foon_add_fuzz_library(foon_fuzz_graph ${_foon_graph_sources})

foon_add_fuzzer(pddl_parser pddl foon_fuzz_pddl)
foon_add_fuzzer(foon_reader foon foon_fuzz_graph)
foon_add_fuzzer(sas_plan sas_plan foon_fuzz_pddl)

# The scene loader and the scene model (no Bullet) need Eigen and yaml-cpp.
find_package(Eigen3 3.3 QUIET NO_MODULE)
find_package(yaml-cpp QUIET)
if(TARGET Eigen3::Eigen AND TARGET yaml-cpp)
  foon_add_fuzz_library(foon_fuzz_scene "${_foon_root}/src/scene/scene_loader.cpp"
                        "${_foon_root}/src/scene/scene.cpp" "${_foon_root}/src/scene/scene_error.cpp"
                        "${_foon_root}/src/scene/object_role.cpp"
                        "${_foon_root}/src/motion/robot_description.cpp"
                        "${_foon_root}/src/planning/size_class.cpp"
                        "${_foon_root}/src/graph/printable.cpp")
  target_link_libraries(foon_fuzz_scene PRIVATE Eigen3::Eigen yaml-cpp)
  foon_add_fuzzer(scene_loader scene foon_fuzz_scene)
  target_link_libraries(foon_scene_loader_fuzz PRIVATE Eigen3::Eigen yaml-cpp)
else()
  message(WARNING "fuzz: Eigen3 or yaml-cpp not found; foon_scene_loader_fuzz is not built")
endif()
