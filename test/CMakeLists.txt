find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per layer (test/<layer>/*_test.cpp); every gtest case is
# its own ctest test, so `ctest -R` selects cases.
function(foon_add_layer_tests layer)
  file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*_test.cpp)
  if(NOT _sources)
    return()
  endif()
  set(_target foon_${layer}_tests)
  add_executable(${_target} ${_sources})
  set(_libs foon::foon)
  if(layer STREQUAL "sim" OR layer STREQUAL "exec_bullet")
    set(_libs foon::bullet)
  elseif(layer STREQUAL "skills")
    # The planner uses the scene model (shapes, cells), compiled into
    # foon::bullet until the scene moves into the Bullet-free library.
    set(_libs foon::foon foon::bullet)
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

foreach(layer graph pddl planning motion skills sim exec exec_bullet apps)
  foon_add_layer_tests(${layer})
endforeach()

# foon_exec's symbolic mode (apps/foon_exec/symbolic_mode.cpp) is tested in-process.
if(TARGET foon_exec_bullet_tests AND TARGET foon_exec_app)
  target_link_libraries(foon_exec_bullet_tests PRIVATE foon_exec_app)
endif()

# foon_exec's HTML report and video (apps/foon_exec/html_report.cpp and the files it
# uses) are tested in-process; the headless-Chromium and video cases only when found.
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
