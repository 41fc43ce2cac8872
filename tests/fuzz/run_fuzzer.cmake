# Runs one fuzzer for a ctest test: -DFUZZER=program -DSCRATCH=dir -DSEEDS=dir -DRUNS=n.
# libFuzzer adds what it finds to its first corpus directory; SCRATCH, emptied first, takes that
# place, so that the committed seeds stay untouched and every run starts from the same inputs.
file(REMOVE_RECURSE ${SCRATCH})
file(MAKE_DIRECTORY ${SCRATCH})
get_filename_component(name ${FUZZER} NAME)
get_filename_component(dir ${SCRATCH} DIRECTORY)
execute_process(
  COMMAND ${FUZZER} -runs=${RUNS} -seed=1 -max_len=4096 -timeout=10 -rss_limit_mb=2048
    -print_final_stats=1 -artifact_prefix=${dir}/${name}- ${SCRATCH} ${SEEDS}
  RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${name} failed (${status}); the input that did it is ${dir}/${name}-*")
endif()
