# Reading and writing meshes (OFF, PLY, OBJ, STL) and labelled manifests.
isc_library(io SOURCES mesh_io.cpp mesh_io_detail.cpp mesh_io_readers.cpp manifest.cpp DEPS isc_core)
isc_fuzz_coverage(mesh_io.cpp mesh_io_detail.cpp mesh_io_readers.cpp manifest.cpp)
