# Shared build settings for the AeroCouple libraries, programs and tests.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
include(GenerateExportHeader)

# Warnings every target of ours gets; the build must stay clean with them on g++ and clang++.
function(aerocouple_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(AEROCOUPLE_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

if(AEROCOUPLE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # The sanitizers' instrumentation makes g++ 12 report -Wmaybe-uninitialized inside libstdc++
    # (std::function in <regex>); GCC documents these as false positives under -fsanitize. The
    # uninstrumented build keeps the warning on.
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()

# libFuzzer exists only in clang. Every target is instrumented for coverage (fuzzer-no-link) so
# that the fuzzers see into the libraries' code, not just their own; the libFuzzer runtime and
# main() are linked into the fuzz targets alone (tests/fuzz).
if(AEROCOUPLE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "AEROCOUPLE_FUZZ=ON needs clang++ (libFuzzer), not "
      "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER}: configure a fresh build directory with "
      "-DCMAKE_CXX_COMPILER=clang++ (or CXX=clang++).")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Declares library `name` (aero, bl, couple): sources from lib<name>/src, public headers in
# lib<name>/include/<name>, an export header, an alias <name>::<name> and install rules with a
# <name>Config.cmake that finds the listed dependencies again (find_dependency).
function(aerocouple_add_library name)
  cmake_parse_arguments(ARG "" "" "PUBLIC_DEPS;PRIVATE_DEPS;CONFIG_DEPS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  add_library(${name} ${sources})
  add_library(${name}::${name} ALIAS ${name})
  set_target_properties(${name} PROPERTIES
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
    POSITION_INDEPENDENT_CODE ON EXPORT_NAME ${name})
  generate_export_header(${name}
    EXPORT_FILE_NAME ${CMAKE_CURRENT_BINARY_DIR}/include/${name}/export.hpp)
  target_include_directories(${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_features(${name} PUBLIC cxx_std_20)
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  aerocouple_set_warnings(${name})

  if(AEROCOUPLE_INSTALL)
    install(TARGETS ${name} EXPORT ${name}Targets
      ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
      LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
      RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
      INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
    install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/${name}
      DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
    install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/${name}/export.hpp
      DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${name})
    set(pkgdir ${CMAKE_INSTALL_LIBDIR}/cmake/${name})
    install(EXPORT ${name}Targets NAMESPACE ${name}:: DESTINATION ${pkgdir})
    set(AEROCOUPLE_CONFIG_DEPS "")
    foreach(dep IN LISTS ARG_CONFIG_DEPS)
      string(APPEND AEROCOUPLE_CONFIG_DEPS "find_dependency(${dep})\n")
    endforeach()
    set(AEROCOUPLE_PACKAGE ${name})
    configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/packageConfig.cmake.in
      ${CMAKE_CURRENT_BINARY_DIR}/${name}Config.cmake INSTALL_DESTINATION ${pkgdir})
    write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/${name}ConfigVersion.cmake
      VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
    install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${name}Config.cmake
      ${CMAKE_CURRENT_BINARY_DIR}/${name}ConfigVersion.cmake DESTINATION ${pkgdir})
  endif()
endfunction()

# Finds a dependency only when its target is not already defined (e.g. by a parent project).
macro(aerocouple_find target)
  if(NOT TARGET ${target})
    find_package(${ARGN})
  endif()
endmacro()
