# Checking, repairing and resampling meshes (CGAL, kept out of the headers).
isc_library(mesh SOURCES mesh_check.cpp resample.cpp DEPS isc_core)
target_link_libraries(isc_mesh PRIVATE CGAL::CGAL)
isc_fuzz_coverage(mesh_check.cpp)
