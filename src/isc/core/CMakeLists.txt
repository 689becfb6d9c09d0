# Plain data and services every stage uses: the mesh type, exceptions,
# checked atomic writes, bounded input files, threads, cancellation, the version.
isc_library(core SOURCES atomic_file.cpp input_file.cpp cancel.cpp interrupt.cpp mesh.cpp parallel.cpp version.cpp DEPS opencv_core Threads::Threads)
set_source_files_properties(version.cpp PROPERTIES COMPILE_DEFINITIONS ISC_VERSION="${PROJECT_VERSION}")
isc_fuzz_coverage(input_file.cpp)
