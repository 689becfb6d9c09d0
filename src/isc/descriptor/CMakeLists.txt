# Polar charts, the ISC-HKS descriptor, its files (its picture: report/),
# the descriptor cache, the pipeline from a mesh file to its descriptor, and
# the chi-squared point cost between two descriptors with the minimum-cost
# assignment it is minimised by (shared by classify/ and correspondence/).
isc_library(descriptor SOURCES chart.cpp descriptor.cpp descriptor_options.cpp descriptor_io.cpp descriptor_cache.cpp
            describe_file.cpp global_descriptor.cpp point_cost.cpp assignment.cpp detail/cache_secret.cpp
            DEPS isc_core isc_io isc_mesh isc_spectral isc_geodesic opencv_core opencv_imgproc)
# Nettle: the cache entries' HMAC-SHA-256 and the cache key's SHA-256.
target_link_libraries(isc_descriptor PRIVATE PkgConfig::NETTLE)
isc_fuzz_coverage(descriptor_io.cpp)
# Out of the stage's unity source (src/CMakeLists.txt): its chart builder's
# state holds a type of the file's own anonymous namespace.
set_source_files_properties(chart.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
