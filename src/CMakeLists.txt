# The isc library, in a few static parts so that a change to one concept
# rebuilds little (CGAL-heavy sources are kept together in isc_mesh).
# Link `isc::isc` for all of it.

function(isc_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC Eigen3::Eigen ${ARG_DEPS} PRIVATE isc_warnings)
endfunction()

isc_library(isc_core SOURCES isc/core/atomic_file.cpp isc/report/colormap.cpp isc/core/input_file.cpp isc/core/mesh.cpp isc/core/parallel.cpp isc/report/png.cpp
            isc/core/version.cpp DEPS opencv_core)
set_source_files_properties(isc/core/version.cpp PROPERTIES COMPILE_DEFINITIONS ISC_VERSION="${PROJECT_VERSION}")
target_link_libraries(isc_core PRIVATE PNG::PNG PUBLIC Threads::Threads)
isc_library(isc_mesh_io SOURCES isc/io/mesh_io.cpp isc/io/mesh_io_detail.cpp isc/io/mesh_io_readers.cpp DEPS isc_core)
isc_library(isc_mesh SOURCES isc/mesh/mesh_check.cpp isc/mesh/resample.cpp DEPS isc_core)
target_link_libraries(isc_mesh PRIVATE CGAL::CGAL)
isc_library(isc_spectral SOURCES isc/spectral/laplacian.cpp isc/spectral/spectrum.cpp isc/spectral/hks.cpp DEPS isc_core)
target_link_libraries(isc_spectral PRIVATE Spectra::Spectra)

isc_library(isc_geodesic SOURCES isc/geodesic/geodesic.cpp isc/geodesic/sampling.cpp DEPS isc_core)
if(ISC_SANITIZE MATCHES "undefined")
  # CGAL 5.5's Eigen_sparse_matrix() leaves m_is_symmetric uninitialized and
  # Heat_method_3 swaps such a member with a fresh matrix: UBSan's "load of a
  # value not valid for bool" inside std::swap, where the garbage only goes to
  # the temporary being destroyed. Runtime suppressions match the innermost
  # (inlined std::swap) frame, so the bool check is left out of this one file.
  set_source_files_properties(isc/geodesic/geodesic.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=bool)
endif()
isc_library(isc_descriptor SOURCES isc/descriptor/chart.cpp isc/descriptor/descriptor.cpp isc/descriptor/descriptor_io.cpp
            DEPS isc_core isc_spectral isc_geodesic opencv_core opencv_imgproc)
target_link_libraries(isc_geodesic PRIVATE CGAL::CGAL)
target_link_libraries(isc_descriptor PRIVATE ZLIB::ZLIB)
isc_library(isc_classify SOURCES isc/io/manifest.cpp isc/classify/matching.cpp isc/classify/template_bank.cpp isc/classify/classify.cpp
            isc/descriptor/descriptor_cache.cpp DEPS isc_core isc_mesh_io isc_descriptor isc_correspondence opencv_core opencv_imgproc)
# Point-to-point correspondence (assignment, chi-squared costs, geodesic error).
isc_library(isc_correspondence SOURCES isc/correspondence/assignment.cpp isc/correspondence/correspondence.cpp DEPS isc_core isc_descriptor isc_geodesic opencv_core)
isc_library(isc_report SOURCES isc/report/plot.cpp isc/report/curve_plot.cpp DEPS isc_core opencv_core opencv_imgproc)

if(ISC_FUZZ)
  # Coverage for libFuzzer in the sources the fuzz targets (tests/fuzz) read
  # through: the mesh readers and check, manifests, banks and their storage.
  # Only there, so that the same sanitizer build runs the test suite at
  # ASan's speed elsewhere (scripts/sanitize.sh); the targets link the
  # fuzzer itself.
  set_source_files_properties(isc/core/input_file.cpp isc/io/mesh_io.cpp isc/io/mesh_io_detail.cpp isc/io/mesh_io_readers.cpp
                              isc/mesh/mesh_check.cpp isc/io/manifest.cpp isc/classify/template_bank.cpp isc/descriptor/descriptor_io.cpp
                              PROPERTIES COMPILE_OPTIONS -fsanitize=fuzzer-no-link)
endif()

set(ISC_PARTS isc_core isc_mesh_io isc_mesh isc_spectral isc_geodesic isc_descriptor isc_classify isc_correspondence
    isc_report)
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
