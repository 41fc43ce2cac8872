# aerocouple geometry: writes the surface and geometry.json for a case and prints the counts; a
# broken case exits 2 and writes nothing.
include(${CMAKE_CURRENT_LIST_DIR}/cli_common.cmake)

# --help of the subcommand.
run_cli(0 help geometry --help)
expect_contains("${help_OUT}" "--format" "geometry --help")
expect_contains("${help_OUT}" "CASE" "geometry --help")

# An example case, XML output.
run_cli(0 ogive geometry ${SOURCE_DIR}/examples/ogive_cylinder.yaml -o ${WORK_DIR}/ogive)
expect_file(${WORK_DIR}/ogive/surface.vtu)
expect_file(${WORK_DIR}/ogive/geometry.json)
foreach(part "panels: " " body, " " fin" "wetted area: " "m^2" "volume: " "m^3" "reference: area "
        "mesh check: ok")
  expect_contains("${ogive_OUT}" "${part}" "geometry summary")
endforeach()
file(READ ${WORK_DIR}/ogive/geometry.json json)
string(JSON total GET "${json}" panels total)
string(JSON body GET "${json}" panels body)
string(JSON fins GET "${json}" panels fins)
string(JSON ok GET "${json}" mesh_check ok)
string(JSON area GET "${json}" reference area_m2)
if(total LESS_EQUAL 0 OR body LESS_EQUAL 0 OR fins LESS_EQUAL 0)
  message(FATAL_ERROR "geometry.json: expected body and fin panels, got total ${total}, body ${body}, fins ${fins}")
endif()
math(EXPR sum "${body} + ${fins}")
if(sum GREATER total)
  message(FATAL_ERROR "geometry.json: body ${body} + fins ${fins} > total ${total}")
endif()
if(NOT ok STREQUAL "ON" AND NOT ok STREQUAL "true")
  message(FATAL_ERROR "geometry.json: mesh check not ok (${ok})")
endif()
# Reference area 'auto': the cross-section pi d^2 / 4 of the 0.1 m body.
if(area LESS 0.00785 OR area GREATER 0.00786)
  message(FATAL_ERROR "geometry.json: reference area ${area}, expected pi 0.1^2 / 4")
endif()
expect_contains("${ogive_OUT}" "${total}" "summary prints the panel total of geometry.json")

# --vtk-format binary: raw appended arrays with UInt64 headers, the components named, smaller than
# the ASCII file of the same mesh.
run_cli(0 ogive_bin geometry ${SOURCE_DIR}/examples/ogive_cylinder.yaml -o ${WORK_DIR}/ogive_bin --vtk-format binary)
file(STRINGS ${WORK_DIR}/ogive_bin/surface.vtu tags REGEX "AppendedData|header_type|component_names")
expect_contains("${tags}" "<AppendedData encoding=\"raw\">" "geometry --vtk-format binary")
expect_contains("${tags}" "header_type=\"UInt64\"" "geometry --vtk-format binary")
expect_contains("${tags}" "Name=\"component_names\"" "geometry --vtk-format binary")
file(SIZE ${WORK_DIR}/ogive/surface.vtu ascii_size)
file(SIZE ${WORK_DIR}/ogive_bin/surface.vtu bin_size)
if(NOT bin_size LESS ascii_size)
  message(FATAL_ERROR "binary surface.vtu ${bin_size} bytes, ASCII ${ascii_size}: expected smaller")
endif()
run_cli(0 help_vtk geometry --help)
expect_contains("${help_vtk_OUT}" "--vtk-format" "geometry --help")
# A bad value: exit 2 from the parser, naming the option; binary with --format vtk: exit 2 too.
run_cli(2 badvtk geometry ${SOURCE_DIR}/examples/ogive_cylinder.yaml -o ${WORK_DIR}/badvtk --vtk-format zip)
expect_contains("${badvtk_ERR}" "--vtk-format" "a bad --vtk-format names the option")
run_cli(2 legacybin geometry -o ${WORK_DIR}/legacybin --format vtk --vtk-format binary)
expect_contains("${legacybin_ERR}" "--vtk-format = binary" "binary with --format vtk")
if(EXISTS ${WORK_DIR}/badvtk OR EXISTS ${WORK_DIR}/legacybin)
  message(FATAL_ERROR "a refused --vtk-format must write nothing")
endif()

# The built-in case (no CASE argument), legacy VTK.
run_cli(0 builtin geometry -o ${WORK_DIR}/builtin --format vtk)
expect_file(${WORK_DIR}/builtin/surface.vtk)
expect_file(${WORK_DIR}/builtin/geometry.json)
expect_contains("${builtin_OUT}" "Wrap-around-fin missile" "built-in case name")
expect_contains("${builtin_OUT}" "waf[3]" "four wrap-around fins")

# A broken case: exit 2, the message names file, line and key, and nothing is written.
run_cli(2 broken geometry ${SOURCE_DIR}/tests/couple/cases/unknown_key.yaml -o ${WORK_DIR}/broken)
expect_contains("${broken_ERR}" "unknown_key.yaml:8:5: fins[0].root_cord" "broken case message")
expect_contains("${broken_ERR}" "did you mean 'root_chord'" "broken case message")
if(EXISTS ${WORK_DIR}/broken)
  message(FATAL_ERROR "a broken case must write nothing, but ${WORK_DIR}/broken exists")
endif()

# A missing case file and a bad --format are bad input too.
run_cli(2 missing geometry ${WORK_DIR}/no_such_case.yaml -o ${WORK_DIR}/missing)
expect_contains("${missing_ERR}" "no such file" "missing case file")
run_cli(2 badformat geometry ${SOURCE_DIR}/examples/ogive_cylinder.yaml --format stl)
if(EXISTS ${WORK_DIR}/missing OR EXISTS ${WORK_DIR}/results)
  message(FATAL_ERROR "bad input must write nothing")
endif()
