# The isc library: a static part per stage folder (src/isc/<stage>/), so
# that a change to one concept rebuilds little and a part links only what
# it needs. Link `isc::isc` for all of it.

# isc_library(STAGE SOURCES ... [DEPS ...]): the static library isc_STAGE
# (alias isc::STAGE) of one folder isc/STAGE/. Every part includes headers
# from src/ as "isc/<stage>/<name>.h", installed as <isc/<stage>/<name>.h>.
# CGAL: the part's own sources use CGAL (linked privately, kept out of its
# headers), so they compile with CGAL's flags. The other parts reuse isc_pch
# and compile as one unity source each (a file that cannot join says so in
# its stage's CMakeLists.txt with SKIP_UNITY_BUILD_INCLUSION); in the
# libFuzzer build, which has no isc_pch, every source compiles on its own.
function(isc_library stage)
  cmake_parse_arguments(ARG "CGAL" "" "SOURCES;DEPS" ${ARGN})
  add_library(isc_${stage} STATIC ${ARG_SOURCES})
  add_library(isc::${stage} ALIAS isc_${stage})
  target_include_directories(isc_${stage} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(isc_${stage} PUBLIC Eigen3::Eigen ${ARG_DEPS} PRIVATE isc_warnings)
  if(ARG_CGAL)
    target_link_libraries(isc_${stage} PRIVATE CGAL::CGAL)
  elseif(TARGET isc_pch)
    target_precompile_headers(isc_${stage} REUSE_FROM isc_pch)
    set_target_properties(isc_${stage} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  endif()
endfunction()

# Eigen, OpenCV's core and the standard headers the parts include, parsed
# once for all of them, in isc_pch: the parsing was two thirds of a typical
# source's compile time, and that time falls by a third (core/mesh.cpp 1.7
# to 1.1 s, classify/classify.cpp 3.5 to 2.5 s). The parts that use CGAL
# compile with its flags and without: its own headers, precompiled, took
# longer to load in each of their sources than they saved. Not in the
# libFuzzer build, whose coverage flags differ from file to file.
if(NOT ISC_FUZZ)
  add_library(isc_pch OBJECT pch.cpp)
  target_link_libraries(isc_pch PRIVATE Eigen3::Eigen opencv_core isc_warnings)
  target_precompile_headers(isc_pch PRIVATE
    <Eigen/Core> <Eigen/Geometry> <Eigen/SparseCore> <opencv2/core.hpp>
    <algorithm> <array> <atomic> <cmath> <cstddef> <cstdint> <cstdio> <cstring> <filesystem> <fstream> <functional>
    <limits> <map> <memory> <mutex> <numeric> <optional> <sstream> <string> <utility> <vector>)
endif()

# isc_fuzz_coverage(SOURCES...): with ISC_FUZZ, libFuzzer coverage for the
# sources the fuzz targets (tests/fuzz) read through: the mesh readers and
# check, manifests, banks and their storage. Only there, so that the same
# sanitizer build runs the test suite at ASan's speed elsewhere
# (scripts/sanitize.sh); the targets link the fuzzer itself.
function(isc_fuzz_coverage)
  if(ISC_FUZZ)
    set_source_files_properties(${ARGN} PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
  endif()
endfunction()

# Stages in the order they depend on each other: each folder's
# CMakeLists.txt names the stages it builds on.
set(ISC_STAGES core io report mesh spectral geodesic descriptor fmap correspondence classify pipeline)
foreach(stage IN LISTS ISC_STAGES)
  add_subdirectory(isc/${stage})
endforeach()

list(TRANSFORM ISC_STAGES PREPEND isc_ OUTPUT_VARIABLE ISC_PARTS)
add_library(isc_all INTERFACE)
target_link_libraries(isc_all INTERFACE ${ISC_PARTS})
add_library(isc::isc ALIAS isc_all)

# --- The installed library: one shared libisc made of every part ----------
# Inside the build tree the tool, tests and benchmarks link the static parts.
# `cmake --install` puts libisc.so, the public headers (include/isc/) and a
# CMake package (lib/cmake/isc) in the prefix, so that a program elsewhere
# builds with find_package(isc CONFIG REQUIRED) and isc::isc. CGAL, Spectra,
# libpng and zlib are linked into libisc; its headers need Eigen and
# OpenCV's core only, which the package finds for the consumer.
if(ISC_INSTALL)
  include(GNUInstallDirs)
  include(CMakePackageConfigHelpers)
  file(GLOB_RECURSE _headers RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS isc/*.h)
  # Internals shared between sources (detail/ folders), not part of the API.
  list(FILTER _headers EXCLUDE REGEX "/detail/")
  file(READ isc/isc.h _umbrella)
  foreach(header IN LISTS _headers)
    if(NOT header STREQUAL "isc/isc.h" AND NOT _umbrella MATCHES "#include \"${header}\"")
      message(FATAL_ERROR "src/isc/isc.h does not include ${header}: add it there, or keep the header out of the install")
    endif()
  endforeach()

  add_library(isc_shared SHARED libisc.cpp)
  foreach(part IN LISTS ISC_PARTS)
    target_sources(isc_shared PRIVATE $<TARGET_OBJECTS:${part}>)
    target_link_libraries(isc_shared PRIVATE $<TARGET_PROPERTY:${part},LINK_LIBRARIES>)
  endforeach()
  target_link_libraries(isc_shared INTERFACE Eigen3::Eigen opencv_core)
  target_include_directories(isc_shared INTERFACE $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  set_target_properties(isc_shared PROPERTIES OUTPUT_NAME isc EXPORT_NAME isc LINKER_LANGUAGE CXX
                                              VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
  install(TARGETS isc_shared EXPORT isc-targets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  foreach(header IN LISTS _headers)
    get_filename_component(_folder ${header} DIRECTORY)
    install(FILES ${header} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${_folder})
  endforeach()

  set(_package_dir ${CMAKE_INSTALL_LIBDIR}/cmake/isc)
  install(EXPORT isc-targets NAMESPACE isc:: DESTINATION ${_package_dir})
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/isc-config.cmake.in
                                ${CMAKE_CURRENT_BINARY_DIR}/isc-config.cmake INSTALL_DESTINATION ${_package_dir})
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/isc-config-version.cmake
                                   COMPATIBILITY SameMinorVersion)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/isc-config.cmake ${CMAKE_CURRENT_BINARY_DIR}/isc-config-version.cmake
                ${PROJECT_SOURCE_DIR}/cmake/isc-opencv.cmake DESTINATION ${_package_dir})
endif()
