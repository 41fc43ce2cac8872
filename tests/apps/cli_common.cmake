# Helpers for the *_cli_test.cmake scripts. include(${CMAKE_CURRENT_LIST_DIR}/cli_common.cmake)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

# run_cli(<expected exit code> <out var prefix> args...): runs aerocouple in WORK_DIR and checks its
# exit code; sets <prefix>_OUT and <prefix>_ERR.
function(run_cli expected prefix)
  execute_process(COMMAND ${AEROCOUPLE} ${ARGN} WORKING_DIRECTORY ${WORK_DIR}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL expected)
    message(FATAL_ERROR "aerocouple ${ARGN}: exit ${rc}, expected ${expected}\nstdout:\n${out}\nstderr:\n${err}")
  endif()
  set(${prefix}_OUT "${out}" PARENT_SCOPE)
  set(${prefix}_ERR "${err}" PARENT_SCOPE)
endfunction()

# expect_contains(<text> <substring> <what>)
function(expect_contains text sub what)
  string(FIND "${text}" "${sub}" pos)
  if(pos EQUAL -1)
    message(FATAL_ERROR "${what}: expected to find '${sub}' in:\n${text}")
  endif()
endfunction()

function(expect_file path)
  if(NOT EXISTS ${path})
    message(FATAL_ERROR "expected file ${path} to exist")
  endif()
endfunction()

# expect_partly_done(<run.json> <what>): the run record says the set is incomplete, with some but
# not all of its points done (a run stopped part way).
function(expect_partly_done path what)
  file(READ ${path} run)
  expect_contains("${run}" "\"complete\": false" "${what}: run.json marked incomplete")
  string(JSON planned GET "${run}" planned points)
  string(JSON done GET "${run}" done points)
  if(done LESS 1 OR NOT done LESS planned)
    message(FATAL_ERROR "${what}: ${done} of ${planned} points done; expected some, not all (the Mach numbers may need to be slower)\n${run}")
  endif()
endfunction()
