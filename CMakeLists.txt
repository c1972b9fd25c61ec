cmake_minimum_required(VERSION 3.22)
project(foon VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Planning and execution of FOON recipes for robots")

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The test suite follows CMake's BUILD_TESTING (include(CTest), ON by default);
# FOON_BUILD_TESTS, the option's earlier name, still sets it when given.
if(DEFINED FOON_BUILD_TESTS)
  set(BUILD_TESTING ${FOON_BUILD_TESTS} CACHE BOOL "Build the testing tree." FORCE)
endif()
option(FOON_BUILD_BENCHMARKS "Build the benchmarks in bench/ (scripts/bench.sh turns it on)" OFF)
# Static libraries by default; -DBUILD_SHARED_LIBS=ON builds libfoon.so and
# libfoon_bullet.so (installed executables find them through a relative RPATH).
option(BUILD_SHARED_LIBS "Build libfoon and libfoon_bullet as shared libraries" OFF)
# OFF: no Bullet at all (not even looked for): foon::foon, the `foon` tool and
# `foon_exec --symbolic` only (scripts/check-no-bullet.sh builds it so).
option(FOON_WITH_BULLET "Build the Bullet simulation (foon::bullet and foon_exec's Bullet modes)" ON)
option(FOON_WARNINGS_AS_ERRORS "Treat compiler warnings as errors (CI)" OFF)
option(FOON_INSTALL_FAST_DOWNWARD "Copy the project's Fast Downward set-up into the install prefix" OFF)
# FOON_SANITIZE=address,undefined: sanitizers on every target (preset `asan`)
include(${PROJECT_SOURCE_DIR}/cmake/Sanitizers.cmake)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
# compile_commands.json: scripts/run-clang-tidy.sh and scripts/check-no-bullet.sh read it.
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Installed executables find the installed shared libraries wherever the
# prefix is moved.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# ---- dependencies (Debian packages) -----------------------------------------
find_package(Threads REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
if(FOON_WITH_BULLET)
  pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
endif()
find_package(urdfdom REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.2 REQUIRED)
include(${PROJECT_SOURCE_DIR}/cmake/FoonOmpl.cmake)

# ---- Fast Downward (installed by scripts/setup.sh into third_party/) ------
file(GLOB _foon_fd_candidates
     "${PROJECT_SOURCE_DIR}/third_party/fast-downward/venv/lib/python3*/site-packages/up_fast_downward/downward/fast-downward.py")
set(_foon_fd_default "")
if(_foon_fd_candidates)
  list(GET _foon_fd_candidates 0 _foon_fd_default)
endif()
set(FOON_FAST_DOWNWARD_DRIVER "${_foon_fd_default}" CACHE FILEPATH
    "Fast Downward driver (fast-downward.py) baked in as the default")
if(FOON_FAST_DOWNWARD_DRIVER)
  message(STATUS "Fast Downward driver: ${FOON_FAST_DOWNWARD_DRIVER}")
else()
  message(WARNING "Fast Downward not found; run scripts/setup.sh or set FOON_FAST_DOWNWARD at run time")
endif()

# ---- warnings ------------------------------------------------------------
add_library(foon_warnings INTERFACE)
target_compile_options(foon_warnings INTERFACE -Wall -Wextra -Wpedantic -Wswitch
                       $<$<BOOL:${FOON_WARNINGS_AS_ERRORS}>:-Werror>)

# ---- the layers, and the libraries made of them ----------------------------
# cmake/FoonLayers.cmake: one OBJECT library foon_layer_<name> per folder of
# src/, in this order, each seeing only its own and the lower layers' headers
# (an upward include does not compile). Users link foon::foon (every
# Bullet-free layer, libfoon) and foon::bullet (the sim layer, libfoon_bullet).
include(${PROJECT_SOURCE_DIR}/cmake/FoonLayers.cmake)

configure_file(cmake/build_config.hpp.in ${PROJECT_BINARY_DIR}/generated/foon_build_config.hpp @ONLY)

set(FOON_LAYERS)
foon_add_layer(graph TOP_HEADERS error.hpp printable.hpp)
foon_add_layer(pddl BELOW graph)
foon_add_layer(planning BELOW pddl TOP_HEADERS perceiver.hpp skill_executor.hpp LIBRARIES Threads::Threads yaml-cpp)
foon_add_layer(motion BELOW planning TOP_HEADERS demonstrator.hpp
               LIBRARIES Eigen3::Eigen urdfdom::urdfdom_model yaml-cpp foon::ompl)
# The scene model (objects, shapes, cells) is what the skills reason about, so
# it sits below them; the skills' world queries answer in its terms.
foon_add_layer(scene BELOW motion LIBRARIES Eigen3::Eigen yaml-cpp)
# Where scene files' `robot: {package: NAME}` is looked for by default (this one file).
set_source_files_properties(src/scene/scene_loader.cpp PROPERTIES COMPILE_DEFINITIONS
  "FOON_INSTALL_DATA_ROOT=\"${CMAKE_INSTALL_FULL_DATADIR}/foon\";FOON_SOURCE_DATA_ROOT=\"${PROJECT_SOURCE_DIR}\"")
foon_add_layer(skills BELOW scene)
foon_add_layer(exec BELOW skills)
set(FOON_BULLET_FREE_LAYERS ${FOON_LAYERS})
if(FOON_WITH_BULLET)
  foon_add_layer(sim BELOW exec LIBRARIES PkgConfig::BULLET Eigen3::Eigen urdfdom::urdfdom_model yaml-cpp)
  foon_check_layer_headers(sim)
endif()

foon_layer_objects(_foon_objects ${FOON_BULLET_FREE_LAYERS})
add_library(foon ${_foon_objects})
add_library(foon::foon ALIAS foon)
set_target_properties(foon PROPERTIES EXPORT_NAME foon VERSION ${PROJECT_VERSION} SOVERSION 0)
target_include_directories(foon
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(foon PUBLIC Eigen3::Eigen urdfdom::urdfdom_model
                      PRIVATE Threads::Threads yaml-cpp foon::ompl)
target_compile_features(foon PUBLIC cxx_std_17)

# ---- foon::bullet: the sim layer (the Bullet world, robot, skills and executor)
set(FOON_HAVE_BULLET_TARGET OFF)
if(FOON_WITH_BULLET AND TARGET foon_layer_sim)
  set(FOON_HAVE_BULLET_TARGET ON)
  foon_layer_objects(_foon_bullet_objects sim)
  add_library(foon_bullet ${_foon_bullet_objects})
  add_library(foon::bullet ALIAS foon_bullet)
  set_target_properties(foon_bullet PROPERTIES EXPORT_NAME bullet VERSION ${PROJECT_VERSION} SOVERSION 0)
  target_include_directories(foon_bullet
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(foon_bullet PUBLIC foon::foon PkgConfig::BULLET yaml-cpp)
endif()

# ---- apps ----------------------------------------------------------------
# --version: the commit, written at build time (cmake/app_build_info.cmake) into
# a header that only apps/common/build_info.cpp includes.
set(FOON_APP_BUILD_INFO ${PROJECT_BINARY_DIR}/generated/foon_app_build_info.hpp)
add_custom_target(foon_app_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUT=${FOON_APP_BUILD_INFO} -P ${PROJECT_SOURCE_DIR}/cmake/app_build_info.cmake
  BYPRODUCTS ${FOON_APP_BUILD_INFO}
  COMMENT "Recording the git commit for --version")
add_library(foon_app_common STATIC apps/common/build_info.cpp)
add_dependencies(foon_app_common foon_app_build_info)
target_include_directories(foon_app_common PUBLIC ${PROJECT_SOURCE_DIR}/apps/common
                           PRIVATE ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(foon_app_common PUBLIC foon::foon PRIVATE foon_warnings)

# foon scene and foon coverage find the data root (data/objects.yaml, robots/) as foon_exec does.
file(GLOB FOON_CLI_APP_SOURCES CONFIGURE_DEPENDS apps/foon/*.cpp)
add_executable(foon_cli ${FOON_CLI_APP_SOURCES} apps/foon_exec/data_root.cpp
               apps/foon_exec/recipe_scene.cpp)
target_include_directories(foon_cli PRIVATE ${PROJECT_SOURCE_DIR}/apps/foon_exec)
set_target_properties(foon_cli PROPERTIES OUTPUT_NAME foon)
target_link_libraries(foon_cli PRIVATE foon::foon foon_app_common CLI11::CLI11 nlohmann_json::nlohmann_json
                      foon_warnings)
set(FOON_APPS foon_cli)
# Without Bullet (FOON_WITH_BULLET=OFF) foon_exec runs --symbolic trials (and
# merge-results, the report) only; FOON_WITH_BULLET=0 leaves the Bullet modes out.
if(EXISTS ${PROJECT_SOURCE_DIR}/apps/foon_exec/main.cpp)
  # Everything of foon_exec but main.cpp, in an internal static library that
  # the tests link too (compiled once, not once per target).
  file(GLOB FOON_EXEC_APP_SOURCES CONFIGURE_DEPENDS apps/foon_exec/*.cpp)
  list(FILTER FOON_EXEC_APP_SOURCES EXCLUDE REGEX "/main\\.cpp$")
  pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)  # the report's snapshots and video frames
  # The report page's HTML, CSS and JavaScript (apps/foon_exec/report/), kept as
  # files to edit and lint, become string-literal headers at build time.
  set(FOON_REPORT_EMBEDDED)
  foreach(part "report.html.in;kReportHtml;report_html.hpp" "report.css;kReportCss;report_css.hpp"
               "report.js;kReportJs;report_js.hpp")
    list(GET part 0 part_file)
    list(GET part 1 part_name)
    list(GET part 2 part_header)
    set(part_input ${PROJECT_SOURCE_DIR}/apps/foon_exec/report/${part_file})
    set(part_output ${PROJECT_BINARY_DIR}/generated/foon_exec/${part_header})
    add_custom_command(OUTPUT ${part_output}
      COMMAND ${CMAKE_COMMAND} -DINPUT=${part_input} -DOUTPUT=${part_output} -DNAME=${part_name}
              -P ${PROJECT_SOURCE_DIR}/apps/foon_exec/report/embed_text.cmake
      DEPENDS ${part_input} ${PROJECT_SOURCE_DIR}/apps/foon_exec/report/embed_text.cmake
      COMMENT "Embedding apps/foon_exec/report/${part_file}" VERBATIM)
    list(APPEND FOON_REPORT_EMBEDDED ${part_output})
  endforeach()
  add_library(foon_exec_app STATIC ${FOON_EXEC_APP_SOURCES} ${FOON_REPORT_EMBEDDED})
  target_include_directories(foon_exec_app PUBLIC ${PROJECT_SOURCE_DIR}/apps/foon_exec
                             PRIVATE ${PROJECT_BINARY_DIR}/generated/foon_exec)
  # The last place data_root.cpp looks: the source tree, for build folders
  # outside it (colcon); an installed tree finds <prefix>/share/foon first.
  set_source_files_properties(apps/foon_exec/data_root.cpp PROPERTIES
    COMPILE_DEFINITIONS "FOON_BUILD_TREE_DATA_ROOT=\"${PROJECT_SOURCE_DIR}\"")
  target_link_libraries(foon_exec_app PUBLIC foon::foon foon_app_common CLI11::CLI11
                        nlohmann_json::nlohmann_json PkgConfig::CAIRO PRIVATE foon_warnings)
  if(FOON_HAVE_BULLET_TARGET)
    target_link_libraries(foon_exec_app PUBLIC foon::bullet)
  endif()
  target_compile_definitions(foon_exec_app PUBLIC FOON_WITH_BULLET=$<BOOL:${FOON_HAVE_BULLET_TARGET}>)
  add_executable(foon_exec apps/foon_exec/main.cpp)
  target_link_libraries(foon_exec PRIVATE foon_exec_app foon_warnings)
  list(APPEND FOON_APPS foon_exec)
endif()

# ---- install -------------------------------------------------------------
# Two export sets: foonTargets (foon::foon) and foonBulletTargets
# (foon::bullet), which the package config loads only when Bullet is found, so
# a project that links foon::foon needs no Bullet (cmake/foonConfig.cmake.in).
install(TARGETS foon EXPORT foonTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(FOON_HAVE_BULLET_TARGET)
  install(TARGETS foon_bullet EXPORT foonBulletTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(EXPORT foonBulletTargets NAMESPACE foon:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/foon)
endif()
install(TARGETS ${FOON_APPS} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(FOON_HAVE_BULLET_TARGET)
  install(DIRECTORY include/foon DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
else()  # the sim layer's headers only with the library that implements them
  install(DIRECTORY include/foon DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} PATTERN sim EXCLUDE)
endif()
install(DIRECTORY data pddl robots DESTINATION ${CMAKE_INSTALL_DATADIR}/foon)
install(EXPORT foonTargets NAMESPACE foon:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/foon)
configure_package_config_file(cmake/foonConfig.cmake.in ${PROJECT_BINARY_DIR}/foonConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/foon
                              PATH_VARS CMAKE_INSTALL_DATADIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/foonConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/foonConfig.cmake ${PROJECT_BINARY_DIR}/foonConfigVersion.cmake
              cmake/FoonOmpl.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/foon)
install(FILES package.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/foon)
if(FOON_INSTALL_FAST_DOWNWARD AND EXISTS "${PROJECT_SOURCE_DIR}/third_party/fast-downward/venv")
  install(DIRECTORY "${PROJECT_SOURCE_DIR}/third_party/fast-downward/venv"
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/foon/fast-downward USE_SOURCE_PERMISSIONS)
endif()

# ---- tests and benchmarks ------------------------------------------------
include(CTest)  # BUILD_TESTING, enable_testing() and the DartConfiguration colcon test expects
if(BUILD_TESTING)
  add_subdirectory(test)
endif()
if(FOON_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
# libFuzzer targets (clang): -DFOON_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++
add_subdirectory(fuzz)
