# libFuzzer targets (AEROCOUPLE_FUZZ=ON, clang++ only; the instrumentation flags are set for the
# whole build in cmake/AeroCoupleHelpers.cmake). Each fuzz_<name>.cpp here becomes a program
# fuzz_<name> and a ctest test fuzz.<name> (label "fuzz") that runs a fixed number of inputs from a
# fixed seed, starting from the committed seed inputs in corpus/<name>/, so that a CI run is
# repeatable; the README (Fuzzing) says how to fuzz for longer.
set(AEROCOUPLE_FUZZ_RUNS 30000 CACHE STRING "Inputs each fuzz.<name> ctest test runs")

file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
set(fuzz_targets "")
foreach(src IN LISTS fuzz_sources)
  get_filename_component(target ${src} NAME_WE)
  string(REGEX REPLACE "^fuzz_" "" name ${target})
  add_executable(${target} ${src})
  target_link_libraries(${target} PRIVATE couple::couple)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  aerocouple_set_warnings(${target})
  list(APPEND fuzz_targets ${target})

  add_test(NAME fuzz.${name}
    COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:${target}>
      -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/corpus/${name}
      -DSEEDS=${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} -DRUNS=${AEROCOUPLE_FUZZ_RUNS}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cmake)
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT 900)
endforeach()

# One name for "every fuzzer and only what it links", for scripts/bootstrap.sh fuzz.
add_custom_target(fuzzers DEPENDS ${fuzz_targets})
