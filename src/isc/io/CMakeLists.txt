# Reading and writing meshes (OFF, PLY, OBJ, STL), labelled manifests and the
# FileStorage documents descriptor files and banks are kept in.
isc_library(io SOURCES mesh_io.cpp mesh_io_detail.cpp mesh_io_readers.cpp manifest.cpp storage.cpp DEPS isc_core)
target_link_libraries(isc_io PRIVATE ZLIB::ZLIB)
isc_fuzz_coverage(mesh_io.cpp mesh_io_detail.cpp mesh_io_readers.cpp manifest.cpp storage.cpp)
# Out of the stage's unity source (src/CMakeLists.txt): storage's detail::
# names would meet the others', and the readers inlined with the rest give
# GCC's maybe-uninitialized analysis a false alarm on the STL reader.
set_source_files_properties(storage.cpp mesh_io_readers.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
