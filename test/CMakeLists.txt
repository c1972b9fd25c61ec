find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per layer (test/<layer>/*_test.cpp); every gtest case is
# its own ctest test, so `ctest -R` selects cases.
function(foon_add_layer_tests layer)
  file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*_test.cpp)
  if(layer STREQUAL "apps" AND NOT TARGET foon::bullet)
    # Built without Bullet: the tools' tests that run foon_exec on the
    # simulated robot are left out; foon_exec --symbolic is checked by
    # scripts/check-no-bullet.sh.
    list(FILTER _sources INCLUDE REGEX "/foon_cli_test\\.cpp$")
  endif()
  if(NOT _sources)
    return()
  endif()
  set(_target foon_${layer}_tests)
  add_executable(${_target} ${_sources})
  set(_libs foon::foon)
  if(layer STREQUAL "sim")
    set(_libs foon::bullet)
  endif()
  target_link_libraries(${_target} PRIVATE ${_libs} GTest::gtest GTest::gtest_main
                        nlohmann_json::nlohmann_json foon_warnings)
  target_include_directories(${_target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
  # The paths a test uses live in one generated source per executable
  # (support/test_paths.hpp), not in compile definitions: the test sources'
  # compile commands then hold no absolute path, and ccache serves them to
  # every clone.
  set(_cli_path "$<TARGET_FILE:foon_cli>")
  set(_exec_path "")
  add_dependencies(${_target} foon_cli)
  if(TARGET foon_exec)
    add_dependencies(${_target} foon_exec)
    set(_exec_path "$<TARGET_FILE:foon_exec>")
  endif()
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/support/test_paths.cpp.in
                 ${CMAKE_CURRENT_BINARY_DIR}/${_target}_paths.cpp.in @ONLY)
  file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/${_target}_paths.cpp
       INPUT ${CMAKE_CURRENT_BINARY_DIR}/${_target}_paths.cpp.in)
  target_sources(${_target} PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/${_target}_paths.cpp)
  target_compile_options(${_target} PRIVATE -include support/test_paths.hpp)
  target_compile_definitions(${_target} PRIVATE
    "FOON_SOURCE_DIR=(::foon::test_paths::source_dir())"
    "FOON_TEST_DATA_DIR=(::foon::test_paths::test_data_dir())"
    "FOON_TEST_LAYER_DIR=(::foon::test_paths::test_layer_dir())"
    "FOON_CLI_PATH=(::foon::test_paths::cli_path())")
  if(TARGET foon_exec)
    target_compile_definitions(${_target} PRIVATE
      "FOON_EXEC_PATH=(::foon::test_paths::exec_path())")
  endif()
  gtest_discover_tests(${_target} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "FOON_TEST_TMP=${CMAKE_CURRENT_BINARY_DIR}/tmp")
endfunction()

# test/<layer>/ for each layer of src/ (test/sim: the Bullet ones) and test/apps.
set(_foon_test_layers graph pddl planning motion scene skills exec apps)
if(TARGET foon::bullet)
  list(APPEND _foon_test_layers sim)
endif()
foreach(layer IN LISTS _foon_test_layers)
  foon_add_layer_tests(${layer})
endforeach()

# foon_exec's symbolic mode, trial recorder, HTML report and video
# (apps/foon_exec/*.cpp) are tested in-process; the headless-Chromium and video
# cases only when found.
if(TARGET foon_apps_tests AND TARGET foon_exec_app)
  target_link_libraries(foon_apps_tests PRIVATE foon_exec_app)
  find_program(FOON_CHROMIUM NAMES chromium chromium-browser google-chrome)
  if(FOON_CHROMIUM)
    target_compile_definitions(foon_apps_tests PRIVATE FOON_CHROMIUM_PATH="${FOON_CHROMIUM}")
  endif()
  find_program(FOON_FFMPEG ffmpeg)
  if(FOON_FFMPEG)
    target_compile_definitions(foon_apps_tests PRIVATE FOON_FFMPEG_PATH="${FOON_FFMPEG}")
  endif()
endif()

# A downstream project built against an installed tree with find_package(foon).
add_test(NAME consumer.find_package
         COMMAND ${CMAKE_COMMAND}
                 -DFOON_BINARY_DIR=${PROJECT_BINARY_DIR}
                 -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_work
                 -DGENERATOR=${CMAKE_GENERATOR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer_test.cmake)
set_tests_properties(consumer.find_package PROPERTIES TIMEOUT 600)

# ---- DMP allocation check ----
# src/motion/dmp.cpp compiled together with its test under Eigen's malloc
# check (EIGEN_RUNTIME_NO_MALLOC only checks in the translation units that
# define it; the check is an assertion, so NDEBUG is removed here).
if(EXISTS ${PROJECT_SOURCE_DIR}/src/motion/dmp.cpp)
  add_executable(foon_dmp_no_malloc_check ${CMAKE_CURRENT_SOURCE_DIR}/motion/dmp_no_malloc_check.cpp
                 ${PROJECT_SOURCE_DIR}/src/motion/dmp.cpp)
  target_include_directories(foon_dmp_no_malloc_check PRIVATE ${PROJECT_SOURCE_DIR}/include)
  target_compile_definitions(foon_dmp_no_malloc_check PRIVATE EIGEN_RUNTIME_NO_MALLOC)
  target_compile_options(foon_dmp_no_malloc_check PRIVATE -UNDEBUG)
  target_link_libraries(foon_dmp_no_malloc_check PRIVATE Eigen3::Eigen GTest::gtest GTest::gtest_main
                        foon_warnings)
  gtest_discover_tests(foon_dmp_no_malloc_check DISCOVERY_TIMEOUT 60)
endif()
# ---- end DMP allocation check ----

# ---- layering: a layer sees its own and the lower layers' headers only ----
# (cmake/FoonLayers.cmake). Each case compiles test/layering/include_one_header.cpp
# with one layer's include directories and one header: a downward or own include
# compiles, an upward include fails with the header not found.
function(foon_add_layering_test layer header expect)
  string(REGEX REPLACE "^foon/|\\.hpp$" "" _what "${header}")
  string(REPLACE "/" "_" _what "${_what}")
  if(expect STREQUAL "compiles")
    set(_name layering.${layer}_sees_${_what})
  else()
    set(_name layering.${layer}_cannot_include_${_what})
  endif()
  add_test(NAME ${_name}
           COMMAND ${CMAKE_COMMAND} -DCOMPILER=${CMAKE_CXX_COMPILER}
                   -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/layering/include_one_header.cpp
                   -DLAYER_INCLUDE_DIRS=${FOON_LAYER_INCLUDE_ROOT}/${layer}.include-dirs
                   -DHEADER=${header} -DEXPECT=${expect}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/layering/check_layer_include.cmake)
endfunction()
foon_add_layering_test(graph foon/graph/foon_graph.hpp compiles)
foon_add_layering_test(graph foon/error.hpp compiles)
foon_add_layering_test(graph foon/planning/planner.hpp fails)
foon_add_layering_test(graph foon/perceiver.hpp fails)
foon_add_layering_test(planning foon/graph/foon_graph.hpp compiles)
foon_add_layering_test(planning foon/perceiver.hpp compiles)
foon_add_layering_test(pddl foon/planning/planner.hpp fails)
foon_add_layering_test(skills foon/motion/kinematic_model.hpp compiles)
foon_add_layering_test(skills foon/scene/scene.hpp compiles)
foon_add_layering_test(scene foon/scene/scene.hpp compiles)
foon_add_layering_test(scene foon/skills/tuning.hpp fails)
foon_add_layering_test(scene foon/exec/symbolic_trial.hpp fails)
foon_add_layering_test(exec foon/scene/symbolic_scene.hpp compiles)
foon_add_layering_test(exec foon/sim/bullet_world.hpp fails)
