# Checking, repairing and resampling meshes (CGAL, kept out of the headers),
# and the intake that reads, repairs and resamples in one call.
isc_library(mesh CGAL SOURCES mesh_check.cpp resample.cpp intake.cpp DEPS isc_core isc_io)
isc_fuzz_coverage(mesh_check.cpp)
