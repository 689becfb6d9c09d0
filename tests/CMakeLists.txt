find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per concept, mirroring src/isc/. Data locations are fixed
# at configure time; tests that need absent data skip with a message.
function(isc_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main isc_warnings)
  target_compile_definitions(${name} PRIVATE
    ISC_DATA_DIR="${ISC_DATA_DIR}"
    ISC_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp"
    ISC_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    ISC_TOOL="$<TARGET_FILE:isc>"
    ISC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(ISC_SANITIZE)  # the CLI fixture bounds memory differently under ASan
    target_compile_definitions(${name} PRIVATE ISC_TEST_SANITIZED=1)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp)

isc_test(test_atomic_file SOURCES atomic_file_test.cpp DEPS isc_core)
isc_test(test_parallel SOURCES parallel_test.cpp DEPS isc_core)
isc_test(test_mesh_io SOURCES mesh_io_test.cpp DEPS isc_mesh_io)
isc_test(test_mesh_check SOURCES mesh_check_test.cpp DEPS isc_mesh isc_mesh_io)
isc_test(test_resample SOURCES resample_test.cpp DEPS isc_mesh isc_mesh_io)
isc_test(test_laplacian SOURCES laplacian_test.cpp DEPS isc_spectral isc_mesh isc_mesh_io)
isc_test(test_spectrum SOURCES spectrum_test.cpp DEPS isc_spectral isc_mesh isc_mesh_io)
isc_test(test_hks SOURCES hks_test.cpp DEPS isc_spectral)
isc_test(test_cli SOURCES cli_test.cpp DEPS isc_mesh_io nlohmann_json::nlohmann_json)
add_dependencies(test_cli isc)
isc_test(test_bank_cli SOURCES bank_cli_test.cpp DEPS isc_mesh_io nlohmann_json::nlohmann_json)
add_dependencies(test_bank_cli isc)
isc_test(test_determinism_cli SOURCES determinism_cli_test.cpp DEPS isc_mesh_io)
add_dependencies(test_determinism_cli isc)
isc_test(test_hostile_input SOURCES hostile_input_test.cpp DEPS isc_mesh_io isc_classify)
add_dependencies(test_hostile_input isc)
isc_test(test_pipeline SOURCES pipeline_test.cpp DEPS isc_spectral isc_mesh isc_mesh_io)
isc_test(test_geodesic SOURCES geodesic_test.cpp DEPS isc_geodesic isc_mesh isc_mesh_io)
isc_test(test_sampling SOURCES sampling_test.cpp DEPS isc_geodesic isc_mesh isc_mesh_io)
isc_test(test_chart SOURCES chart_test.cpp DEPS isc_descriptor)
isc_test(test_descriptor SOURCES descriptor_test.cpp DEPS isc_descriptor isc_mesh isc_mesh_io)
isc_test(test_plot SOURCES plot_test.cpp DEPS isc_report)
isc_test(test_manifest SOURCES manifest_test.cpp DEPS isc_classify)
isc_test(test_matching SOURCES matching_test.cpp DEPS isc_classify)
isc_test(test_template_bank SOURCES template_bank_test.cpp DEPS isc_classify ZLIB::ZLIB)
isc_test(test_descriptor_cache SOURCES descriptor_cache_test.cpp DEPS isc_classify)
isc_test(test_assignment SOURCES assignment_test.cpp DEPS isc_correspondence)
isc_test(test_correspondence SOURCES correspondence_test.cpp DEPS isc_correspondence isc_mesh isc_mesh_io)
isc_test(test_match_cli SOURCES match_cli_test.cpp DEPS isc_mesh_io nlohmann_json::nlohmann_json)
add_dependencies(test_match_cli isc)
