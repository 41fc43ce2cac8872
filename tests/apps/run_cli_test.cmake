# aerocouple run: the main job on a small case: the files it writes, a failed Mach
# number recorded without stopping the run, and a bad case that exits 2 and writes nothing.
include(${CMAKE_CURRENT_LIST_DIR}/cli_common.cmake)

# Ogive-cylinder, coarse mesh; M = 1.0 lies in the transonic band (refused, recorded): the others
# are written and the exit code says that some points have no numbers (3).
file(WRITE ${WORK_DIR}/small.yaml
"name: small ogive-cylinder
body: {diameter: 0.1, nose: {shape: tangent_ogive, length: 0.3}, sections: [{shape: cylinder, length: 0.7}]}
flow: {mach: [0.5, 1.0, 2.0], alpha_deg: [0, 2], beta_deg: [0], altitude: 0, transition: turbulent}
mesh: {body_rings: 30, panels_per_ring: 8}
coupling: {mode: transpiration, max_iterations: 8}
")
run_cli(3 ok run small.yaml -o out --meridians 2 -q)
foreach(f results.csv results.json surface_0.50.vtu surface_2.00.vtu)
  expect_file(${WORK_DIR}/out/${f})
endforeach()
# surface.pvd lists exactly the surface files written (the refused M = 1.0 has none), in sweep
# order, the time being the Mach number.
expect_file(${WORK_DIR}/out/surface.pvd)
file(READ ${WORK_DIR}/out/surface.pvd pvd)
string(REGEX MATCHALL "<DataSet timestep=\"[^\"]*\" group=\"\" part=\"0\" file=\"[^\"]*\"/>" datasets "${pvd}")
set(listed "")
set(steps "")
foreach(d IN LISTS datasets)
  string(REGEX REPLACE ".*file=\"([^\"]*)\".*" "\\1" f "${d}")
  string(REGEX REPLACE ".*timestep=\"([^\"]*)\".*" "\\1" t "${d}")
  list(APPEND listed ${f})
  list(APPEND steps ${t})
endforeach()
file(GLOB written RELATIVE ${WORK_DIR}/out ${WORK_DIR}/out/surface_*.vtu)
if(NOT listed STREQUAL "surface_0.50.vtu;surface_2.00.vtu" OR NOT written STREQUAL listed)
  message(FATAL_ERROR "surface.pvd lists '${listed}', the folder has '${written}':\n${pvd}")
endif()
if(NOT steps STREQUAL "0.5;2")
  message(FATAL_ERROR "surface.pvd timesteps '${steps}', expected the Mach numbers 0.5;2:\n${pvd}")
endif()
file(STRINGS ${WORK_DIR}/out/surface_0.50.vtu ascii_tags REGEX "AppendedData|component_names")
expect_contains("${ascii_tags}" "component_names" "the components named in the surface file")
if(ascii_tags MATCHES "AppendedData")
  message(FATAL_ERROR "the default surface files are ASCII, yet one has appended data")
endif()

# The case key output.vtk_encoding: binary gives raw appended surface files; --vtk-encoding ascii
# overrides it.
file(WRITE ${WORK_DIR}/bin.yaml
"name: small ogive-cylinder, binary surfaces
body: {diameter: 0.1, nose: {shape: tangent_ogive, length: 0.3}, sections: [{shape: cylinder, length: 0.7}]}
flow: {mach: [2.0], alpha_deg: [0], beta_deg: [0], altitude: 0, transition: turbulent}
mesh: {body_rings: 30, panels_per_ring: 8}
coupling: {mode: pressure}
output: {vtk_encoding: binary}
")
run_cli(0 bin run bin.yaml -o out_bin --meridians 1 -q --no-plots)
file(STRINGS ${WORK_DIR}/out_bin/surface_2.00.vtu bin_tags REGEX "AppendedData|header_type")
expect_contains("${bin_tags}" "<AppendedData encoding=\"raw\">" "output.vtk_encoding: binary")
expect_contains("${bin_tags}" "header_type=\"UInt64\"" "output.vtk_encoding: binary")
run_cli(0 bin_ascii run bin.yaml -o out_bin_ascii --meridians 1 -q --no-plots --vtk-encoding ascii)
file(STRINGS ${WORK_DIR}/out_bin_ascii/surface_2.00.vtu override_tags REGEX "AppendedData")
if(override_tags)
  message(FATAL_ERROR "--vtk-encoding ascii must override output.vtk_encoding: binary")
endif()
file(SIZE ${WORK_DIR}/out_bin/surface_2.00.vtu bin_size)
file(SIZE ${WORK_DIR}/out_bin_ascii/surface_2.00.vtu ascii_size)
if(NOT bin_size LESS ascii_size)
  message(FATAL_ERROR "binary surface ${bin_size} bytes, ASCII ${ascii_size}: expected smaller")
endif()

# A bad --vtk-encoding is refused by the parser (exit 2, the option named) before any computing; so
# is a bad output.vtk_encoding (the key named), and binary with the legacy format.
run_cli(2 badvtk run small.yaml -o out_badvtk -q --vtk-encoding base64)
expect_contains("${badvtk_ERR}" "--vtk-encoding" "a bad --vtk-encoding names the option")
file(WRITE ${WORK_DIR}/badkey.yaml
"body: {diameter: 0.1, nose: {shape: cone, length: 0.3}}
output: {vtk_encoding: hex}
")
run_cli(2 badkey run badkey.yaml -o out_badkey -q)
expect_contains("${badkey_ERR}" "output.vtk_encoding" "a bad output.vtk_encoding names the key")
file(WRITE ${WORK_DIR}/legacy.yaml
"body: {diameter: 0.1, nose: {shape: cone, length: 0.3}}
output: {format: vtk}
")
run_cli(2 legacybin run legacy.yaml -o out_legacybin -q --vtk-encoding binary)
expect_contains("${legacybin_ERR}" "--vtk-encoding = binary" "binary with the legacy format")
foreach(d out_badvtk out_badkey out_legacybin)
  if(EXISTS ${WORK_DIR}/${d})
    message(FATAL_ERROR "refused input must write nothing, but ${d} exists")
  endif()
endforeach()

run_cli(0 runhelp run --help)
expect_contains("${runhelp_OUT}" "--vtk-encoding" "run --help")
expect_contains("${runhelp_OUT}" "ParaView reads both" "run --help")

file(READ ${WORK_DIR}/out/results.csv csv)
expect_contains("${csv}"
  "mach,alpha_deg,beta_deg,CN,CM,CA,CY,CLN,CLL,CL,CD,XCP [l_ref],CNA [1/rad],CMA [1/rad],CYB [1/rad],CLNB [1/rad],CLLB [1/rad],CD_pressure,CD_friction,CD_base,CD0,CN_viscous,iterations,flags"
  "results.csv header")
expect_contains("${csv}" "transonic_refused" "transonic Mach recorded")
if(csv MATCHES "nan|inf")
  message(FATAL_ERROR "results.csv contains nan/inf:\n${csv}")
endif()
string(REGEX MATCHALL "\n" lines "${csv}")
list(LENGTH lines nlines)
if(NOT nlines EQUAL 7)
  message(FATAL_ERROR "results.csv: expected header + 6 rows, got ${nlines} lines:\n${csv}")
endif()
file(READ ${WORK_DIR}/out/results.json json)
expect_contains("${json}" "\"area_m2\"" "reference area in results.json")
expect_contains("${json}" "\"history\"" "coupling history in results.json")
find_program(GNUPLOT gnuplot)
if(GNUPLOT)
  foreach(f cd_vs_mach.png cd_vs_mach.svg cp_x.png cf_x.svg)
    expect_file(${WORK_DIR}/out/${f})
  endforeach()
endif()

# The transonic band filled by interpolation: numbers, flagged in the CSV and the JSON.
file(WRITE ${WORK_DIR}/interp.yaml
"name: small ogive-cylinder, transonic interpolated
body: {diameter: 0.1, nose: {shape: tangent_ogive, length: 0.3}, sections: [{shape: cylinder, length: 0.7}]}
flow: {mach: [0.5, 1.0, 2.0], alpha_deg: [0], beta_deg: [0], altitude: 0, transition: turbulent}
mesh: {body_rings: 30, panels_per_ring: 8}
coupling: {mode: pressure}
transonic: {fill: interpolate}
")
run_cli(0 interp run interp.yaml -o out_interp --meridians 1 -q --no-vtk)
file(READ ${WORK_DIR}/out_interp/results.csv icsv)
expect_contains("${icsv}" "transonic_interpolated" "interpolated transonic row flagged in results.csv")
if(icsv MATCHES "transonic_refused")
  message(FATAL_ERROR "the interpolated band must not be refused:\n${icsv}")
endif()
file(READ ${WORK_DIR}/out_interp/results.json ijson)
expect_contains("${ijson}" "transonic_interpolated" "interpolated transonic point flagged in results.json")

# A bad case: exit 2, message, and no output folder.
file(WRITE ${WORK_DIR}/bad.yaml "name: bad\nbody: {diameter: -1}\n")
run_cli(2 bad run bad.yaml -o out_bad -q)
expect_contains("${bad_ERR}" "error" "bad case message")
if(EXISTS ${WORK_DIR}/out_bad)
  message(FATAL_ERROR "a bad case must write nothing, but out_bad exists")
endif()

# No requested point computed (only a transonic Mach number): exit 1, the refused rows written.
file(WRITE ${WORK_DIR}/none.yaml
"name: nothing computable
body: {diameter: 0.1, nose: {shape: tangent_ogive, length: 0.3}, sections: [{shape: cylinder, length: 0.7}]}
flow: {mach: [1.0], alpha_deg: [0]}
mesh: {body_rings: 30, panels_per_ring: 8}
")
run_cli(1 none run none.yaml -o out_none -q --no-plots)
file(READ ${WORK_DIR}/out_none/results.csv ncsv)
expect_contains("${ncsv}" "transonic_refused" "the refused row is written")

# An output folder that cannot be made (a file of that name): exit 2 before any computing.
file(WRITE ${WORK_DIR}/a_file "x")
run_cli(2 notdir run small.yaml -o a_file -q)
expect_contains("${notdir_ERR}" "cannot create the output folder" "output folder refused up front")

# Control characters from the file (a YAML "\\e" is ESC) are escaped on the terminal, not sent raw:
# the unknown key is echoed as bad\x1b[2Jkey.
string(ASCII 27 esc)
file(WRITE ${WORK_DIR}/esc.yaml "body: {diameter: 0.1, nose: {shape: cone, length: 0.3}}\n\"bad\\e[2Jkey\": 1\n")
run_cli(2 esc run esc.yaml -o out_esc)
string(FIND "${esc_ERR}${esc_OUT}" "${esc}" raw)
if(NOT raw EQUAL -1)
  message(FATAL_ERROR "an escape character reached the terminal:\n${esc_ERR}")
endif()
expect_contains("${esc_ERR}" "bad\\x1b[2Jkey" "the key shown escaped")
