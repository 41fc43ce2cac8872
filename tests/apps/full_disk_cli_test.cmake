# A write that fails part way (a full disk) stops the run with exit 1 and the file and the reason on
# stderr; the tables and checkpoints already written stay, no temporary file is left, run.json says
# incomplete, and --resume finishes the set once there is room. The full disk is a file-size limit
# (ulimit -f, with SIGXFSZ ignored so that the write fails with EFBIG instead of killing the
# program): the checkpoints (about 190 kB each) fit under it, the surface files (about 500 kB) do
# not. dash counts the limit in 512-byte blocks, bash in 1024: 400 blocks is 200 or 400 kB.
include(${CMAKE_CURRENT_LIST_DIR}/cli_common.cmake)

file(WRITE ${WORK_DIR}/disk.yaml "name: disk
body: {diameter: 0.1, nose: {shape: tangent_ogive, length: 0.3}, sections: [{shape: cylinder, length: 0.7}]}
fins: [{count: 4, root_chord: 0.08, tip_chord: 0.04, span: 0.06, leading_edge_x: 0.9}]
flow: {mach: [0.5, 2.0], alpha_deg: [0, 4], beta_deg: [0], altitude: 0}
mesh: {body_rings: 40, panels_per_ring: 16}
coupling: {mode: pressure}
")
execute_process(
  COMMAND sh -c "trap '' XFSZ; ulimit -f 400 && exec \"$0\" run disk.yaml -o out -q --no-plots --threads 1"
          ${AEROCOUPLE}
  WORKING_DIRECTORY ${WORK_DIR}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "a failed write: exit ${rc}, expected 1\nstdout:\n${out}\nstderr:\n${err}")
endif()
expect_contains("${err}" "cannot write out/surface_0.50.vtu: File too large" "the file and the reason")
foreach(f results.csv results.json checkpoint/0.json checkpoint/1.json)
  expect_file(${WORK_DIR}/out/${f})
endforeach()
file(READ ${WORK_DIR}/out/run.json run)
expect_contains("${run}" "\"complete\": false" "the set is marked incomplete")
file(GLOB_RECURSE left ${WORK_DIR}/out/*tmp*)
if(left)
  message(FATAL_ERROR "temporary files left behind: ${left}")
endif()
if(EXISTS ${WORK_DIR}/out/surface_0.50.vtu)
  message(FATAL_ERROR "a surface file that could not be written must not exist half-written")
endif()

# With room again, --resume keeps both Mach numbers and writes the missing files.
run_cli(0 resumed run disk.yaml -o out -q --no-plots --threads 1 --resume)
foreach(f surface_0.50.vtu surface_2.00.vtu surface.pvd)
  expect_file(${WORK_DIR}/out/${f})
endforeach()
file(READ ${WORK_DIR}/out/run.json run)
expect_contains("${run}" "\"complete\": true" "the resumed set is complete")
