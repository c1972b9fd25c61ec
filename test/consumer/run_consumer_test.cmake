# ctest driver: install libfoon from FOON_BINARY_DIR into a private prefix,
# configure and build test/consumer against it with find_package(foon), run it.
# Inputs: FOON_BINARY_DIR, CONSUMER_SOURCE_DIR, WORK_DIR, GENERATOR.
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")

function(run_step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "step failed (${rc}): ${ARGN}\n${out}\n${err}")
  endif()
endfunction()

run_step(${CMAKE_COMMAND} --install "${FOON_BINARY_DIR}" --prefix "${prefix}")
foreach(f include/foon/graph/foon_graph.hpp lib/cmake/foon/foonConfig.cmake
          lib/cmake/foon/foonConfigVersion.cmake bin/foon share/foon/data/recipes/greek_salad.txt
          share/foon/pddl share/foon/robots)
  if(NOT EXISTS "${prefix}/${f}")
    message(FATAL_ERROR "installed tree lacks ${f}")
  endif()
endforeach()
run_step(${CMAKE_COMMAND} -S "${CONSUMER_SOURCE_DIR}" -B "${WORK_DIR}/build" -G "${GENERATOR}"
         "-DCMAKE_PREFIX_PATH=${prefix}")
run_step(${CMAKE_COMMAND} --build "${WORK_DIR}/build")
execute_process(COMMAND "${WORK_DIR}/build/foon_consumer" RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
message(STATUS "${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "consumer failed (${rc})")
endif()

# The installed tree is relocatable: moved to another prefix, its foon_exec
# finds its recipes, scenes and micro domain in <prefix>/share/foon from its
# own location, with no FOON_DATA_ROOT and the working directory outside both.
if(EXISTS "${prefix}/bin/foon_exec")
  set(moved "${WORK_DIR}/moved-prefix")
  file(RENAME "${prefix}" "${moved}")
  file(MAKE_DIRECTORY "${WORK_DIR}/elsewhere")
  execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=FOON_DATA_ROOT
                          "${moved}/bin/foon_exec" --recipe greek_salad --symbolic --quiet
                  WORKING_DIRECTORY "${WORK_DIR}/elsewhere"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "installed foon_exec, prefix moved, failed (${rc}):\n${out}\n${err}")
  endif()
endif()
file(REMOVE_RECURSE "${WORK_DIR}")
