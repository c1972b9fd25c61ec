// The folders and programs a test uses, as strings fixed when the suite is
// configured (test/support/test_paths.cpp.in, one generated file per test
// executable). The macros FOON_SOURCE_DIR, FOON_TEST_DATA_DIR,
// FOON_TEST_LAYER_DIR, FOON_CLI_PATH and FOON_EXEC_PATH name them
// (test/CMakeLists.txt): they are function calls, not literals, so that no
// absolute path is part of a test's compile command and the compiler cache
// serves the same objects to every clone and build folder. Each is a
// NUL-terminated absolute path valid for the life of the program.
#pragma once

namespace foon::test_paths {

const char* source_dir();      // the source tree (data/, pddl/, robots/, test/)
const char* test_data_dir();   // test/data
const char* test_layer_dir();  // test/<layer> of this executable
const char* cli_path();        // the built `foon`
const char* exec_path();       // the built `foon_exec` ("" when not built)

}  // namespace foon::test_paths
