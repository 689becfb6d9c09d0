# Benchmark programs (see BENCHMARKS.md). Not run by the test suite.
add_executable(spectrum_bench spectrum_bench.cpp)
target_link_libraries(spectrum_bench PRIVATE isc::isc CLI11::CLI11 isc_warnings)
add_executable(geodesic_bench geodesic_bench.cpp)
target_link_libraries(geodesic_bench PRIVATE isc::isc CLI11::CLI11 isc_warnings)
add_executable(assignment_bench assignment_bench.cpp)
target_link_libraries(assignment_bench PRIVATE isc::isc CLI11::CLI11 isc_warnings)
add_executable(bank_scale_bench bank_scale_bench.cpp)
target_link_libraries(bank_scale_bench PRIVATE isc::isc CLI11::CLI11 isc_warnings)
