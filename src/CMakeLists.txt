# The isc library, in a few static parts so that a change to one concept
# rebuilds little (CGAL-heavy sources are kept together in isc_mesh).
# Link `isc::isc` for all of it.

function(isc_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC Eigen3::Eigen ${ARG_DEPS} PRIVATE isc_warnings)
endfunction()

isc_library(isc_core SOURCES isc/atomic_file.cpp isc/colormap.cpp isc/input_file.cpp isc/mesh.cpp isc/parallel.cpp isc/png.cpp DEPS opencv_core)
target_link_libraries(isc_core PRIVATE PNG::PNG PUBLIC Threads::Threads)
isc_library(isc_mesh_io SOURCES isc/mesh_io.cpp isc/mesh_io_detail.cpp isc/mesh_io_readers.cpp DEPS isc_core)
isc_library(isc_mesh SOURCES isc/mesh_check.cpp isc/resample.cpp DEPS isc_core)
target_link_libraries(isc_mesh PRIVATE CGAL::CGAL)
isc_library(isc_spectral SOURCES isc/laplacian.cpp isc/spectrum.cpp isc/hks.cpp DEPS isc_core)
target_link_libraries(isc_spectral PRIVATE Spectra::Spectra)

isc_library(isc_geodesic SOURCES isc/geodesic.cpp isc/sampling.cpp DEPS isc_core)
if(ISC_SANITIZE MATCHES "undefined")
  # CGAL 5.5's Eigen_sparse_matrix() leaves m_is_symmetric uninitialized and
  # Heat_method_3 swaps such a member with a fresh matrix: UBSan's "load of a
  # value not valid for bool" inside std::swap, where the garbage only goes to
  # the temporary being destroyed. Runtime suppressions match the innermost
  # (inlined std::swap) frame, so the bool check is left out of this one file.
  set_source_files_properties(isc/geodesic.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=bool)
endif()
isc_library(isc_descriptor SOURCES isc/chart.cpp isc/descriptor.cpp isc/descriptor_io.cpp
            DEPS isc_core isc_spectral isc_geodesic opencv_core opencv_imgproc)
target_link_libraries(isc_geodesic PRIVATE CGAL::CGAL)
target_link_libraries(isc_descriptor PRIVATE ZLIB::ZLIB)
isc_library(isc_classify SOURCES isc/manifest.cpp isc/matching.cpp isc/template_bank.cpp isc/classify.cpp
            isc/descriptor_cache.cpp DEPS isc_core isc_descriptor isc_correspondence opencv_core opencv_imgproc)
# Point-to-point correspondence (assignment, chi-squared costs, geodesic error).
isc_library(isc_correspondence SOURCES isc/assignment.cpp isc/correspondence.cpp DEPS isc_core isc_descriptor isc_geodesic opencv_core)
isc_library(isc_report SOURCES isc/plot.cpp isc/curve_plot.cpp DEPS isc_core opencv_core opencv_imgproc)

add_library(isc_all INTERFACE)
target_link_libraries(isc_all INTERFACE isc_core isc_mesh_io isc_mesh isc_spectral isc_geodesic isc_descriptor isc_classify isc_correspondence isc_report)
add_library(isc::isc ALIAS isc_all)
