# Checking, repairing and resampling meshes (CGAL, kept out of the headers),
# and the intake that reads, repairs and resamples in one call.
isc_library(mesh SOURCES mesh_check.cpp resample.cpp intake.cpp DEPS isc_core isc_io)
target_link_libraries(isc_mesh PRIVATE CGAL::CGAL)
isc_fuzz_coverage(mesh_check.cpp)
