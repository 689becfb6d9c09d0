find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per concept, mirroring src/isc/. Data locations are fixed
# at configure time; tests that need absent data skip with a message.
# Labels (ctest -L): unit (a library concept), cli (the isc tool end to
# end), hostile (malformed input through the tool), install. The sanitizer
# run (scripts/sanitize.sh) takes unit and hostile.
# What every test program compiles with. The test programs mostly call the
# library, which keeps the build's optimization; their own code at -O1
# compiles a quarter faster, and the test programs are half of every build's
# compile time.
function(isc_test_flags name)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE GTest::gtest isc_warnings)
  target_compile_options(${name} PRIVATE -O1)
  target_compile_definitions(${name} PRIVATE
    ISC_DATA_DIR="${ISC_DATA_DIR}"
    ISC_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp"
    ISC_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    ISC_TOOL="$<TARGET_FILE:isc>"
    ISC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    ISC_PROJECT_VERSION="${PROJECT_VERSION}")
  if(ISC_SANITIZE)  # the CLI fixture bounds memory differently under ASan
    target_compile_definitions(${name} PRIVATE ISC_TEST_SANITIZED=1)
  endif()
endfunction()

# GoogleTest, OpenCV's core, Eigen and the standard headers the tests share,
# parsed once for all of them (2.6 s of a test program's typical 6 s; most
# of the rest is instantiating and generating code): every test program
# reuses this target's precompiled header, built with the same flags (a
# program itself, so that its code is position-independent in the same way;
# it has no tests and is not run). Measured on 2 cores, the release build's
# test programs take 140 s instead of 177 s, the sanitizer build's 5 % less.
add_executable(isc_test_pch EXCLUDE_FROM_ALL support/pch.cpp)
isc_test_flags(isc_test_pch)
target_link_libraries(isc_test_pch PRIVATE isc_core GTest::gtest_main)
target_precompile_headers(isc_test_pch PRIVATE
  <gtest/gtest.h> <opencv2/core.hpp> <Eigen/Core> <Eigen/Geometry> <Eigen/SparseCore>
  <algorithm> <cmath> <cstdint> <filesystem> <fstream> <limits> <map> <numeric> <random> <set> <sstream>
  <string> <vector>)

function(isc_test name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES;DEPS" ${ARGN})
  if(NOT ARG_LABEL)
    set(ARG_LABEL unit)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  isc_test_flags(${name})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest_main)
  target_precompile_headers(${name} REUSE_FROM isc_test_pch)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS ${ARG_LABEL})
  if(ARG_LABEL MATCHES "^(unit|hostile)$")
    set_property(GLOBAL APPEND PROPERTY ISC_SANITIZE_SUITE ${name})
  endif()
endfunction()
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp)

isc_test(test_atomic_file SOURCES core/atomic_file_test.cpp DEPS isc_core)
isc_test(test_interrupt SOURCES core/interrupt_test.cpp DEPS isc_core)
isc_test(test_parallel SOURCES core/parallel_test.cpp DEPS isc_core)
isc_test(test_cancel SOURCES core/cancel_test.cpp DEPS isc_core)
isc_test(test_mesh SOURCES core/mesh_test.cpp DEPS isc_core)
isc_test(test_mesh_io SOURCES io/mesh_io_test.cpp DEPS isc_io)
isc_test(test_mesh_check SOURCES mesh/mesh_check_test.cpp DEPS isc_mesh isc_io)
isc_test(test_resample SOURCES mesh/resample_test.cpp DEPS isc_mesh isc_io)
isc_test(test_intake SOURCES mesh/intake_test.cpp DEPS isc_mesh isc_io)
isc_test(test_laplacian SOURCES spectral/laplacian_test.cpp DEPS isc_spectral isc_mesh isc_io LABEL numeric)
isc_test(test_spectrum SOURCES spectral/spectrum_test.cpp DEPS isc_spectral isc_mesh isc_io)
isc_test(test_hks SOURCES spectral/hks_test.cpp DEPS isc_spectral)
isc_test(test_wks SOURCES spectral/wks_test.cpp DEPS isc_spectral LABEL numeric)
isc_test(test_sihks SOURCES spectral/sihks_test.cpp DEPS isc_spectral LABEL numeric)
isc_test(test_mesh_hks SOURCES spectral/mesh_hks_test.cpp DEPS isc_spectral)
isc_test(test_cli SOURCES cli/cli_test.cpp DEPS isc_io isc_report nlohmann_json::nlohmann_json LABEL cli)
add_dependencies(test_cli isc)
isc_test(test_bank_cli SOURCES cli/bank_cli_test.cpp DEPS isc_io nlohmann_json::nlohmann_json LABEL cli)
add_dependencies(test_bank_cli isc)
isc_test(test_retrieval_cli SOURCES cli/retrieval_cli_test.cpp DEPS isc_io nlohmann_json::nlohmann_json LABEL cli)
add_dependencies(test_retrieval_cli isc)
isc_test(test_determinism_cli SOURCES cli/determinism_cli_test.cpp DEPS isc_io LABEL cli)
add_dependencies(test_determinism_cli isc)
isc_test(test_cache_cli SOURCES cli/cache_cli_test.cpp DEPS isc_io LABEL cli)
add_dependencies(test_cache_cli isc)
isc_test(test_hostile_input SOURCES cli/hostile_input_test.cpp DEPS isc_io isc_classify ZLIB::ZLIB LABEL hostile)
add_dependencies(test_hostile_input isc)
isc_test(test_pipeline SOURCES spectral/pipeline_test.cpp DEPS isc_spectral isc_mesh isc_io)
isc_test(test_geodesic SOURCES geodesic/geodesic_test.cpp DEPS isc_geodesic isc_mesh isc_io)
isc_test(test_sampling SOURCES geodesic/sampling_test.cpp DEPS isc_geodesic isc_mesh isc_io)
isc_test(test_chart SOURCES descriptor/chart_test.cpp DEPS isc_descriptor)
isc_test(test_descriptor SOURCES descriptor/descriptor_test.cpp DEPS isc_descriptor isc_report isc_mesh isc_io)
isc_test(test_global_descriptor SOURCES descriptor/global_descriptor_test.cpp DEPS isc_descriptor)
isc_test(test_plot SOURCES report/plot_test.cpp DEPS isc_report)
isc_test(test_colormap SOURCES report/colormap_test.cpp DEPS isc_report)
isc_test(test_curve_plot SOURCES report/curve_plot_test.cpp DEPS isc_report)
isc_test(test_manifest SOURCES io/manifest_test.cpp DEPS isc_classify)
isc_test(test_matching SOURCES classify/matching_test.cpp DEPS isc_classify)
isc_test(test_template_bank SOURCES classify/template_bank_test.cpp DEPS isc_classify ZLIB::ZLIB)
isc_test(test_bank_binary SOURCES classify/bank_binary_test.cpp DEPS isc_classify ZLIB::ZLIB)
isc_test(test_template_products SOURCES classify/template_products_test.cpp DEPS isc_classify)
isc_test(test_distance SOURCES classify/distance_test.cpp DEPS isc_classify)
isc_test(test_retrieval SOURCES classify/retrieval_test.cpp DEPS isc_classify)
isc_test(test_e_measure_depth SOURCES classify/e_measure_depth_test.cpp DEPS isc_classify)
isc_test(test_fused_distance SOURCES classify/fused_distance_test.cpp DEPS isc_classify)
isc_test(test_descriptor_cache SOURCES descriptor/descriptor_cache_test.cpp DEPS isc_classify)
isc_test(test_describe_file SOURCES descriptor/describe_file_test.cpp DEPS isc_descriptor)
isc_test(test_functional_map SOURCES fmap/functional_map_test.cpp DEPS isc_correspondence LABEL numeric)
isc_test(test_assignment SOURCES descriptor/assignment_test.cpp DEPS isc_descriptor)
isc_test(test_point_cost SOURCES descriptor/point_cost_test.cpp DEPS isc_descriptor)
isc_test(test_correspondence SOURCES correspondence/correspondence_test.cpp DEPS isc_correspondence isc_mesh isc_io)
isc_test(test_evaluation SOURCES correspondence/evaluation_test.cpp DEPS isc_correspondence)
isc_test(test_match_cli SOURCES cli/match_cli_test.cpp DEPS isc_io nlohmann_json::nlohmann_json LABEL cli)
add_dependencies(test_match_cli isc)
isc_test(test_output_safety SOURCES cli/output_safety_test.cpp DEPS isc_io LABEL hostile)
add_dependencies(test_output_safety isc)
isc_test(test_promises_cli SOURCES cli/promises_cli_test.cpp DEPS isc_io isc_report nlohmann_json::nlohmann_json LABEL cli)
add_dependencies(test_promises_cli isc)
isc_test(test_cost_limits_cli SOURCES cli/cost_limits_test.cpp DEPS isc_io LABEL cli)
add_dependencies(test_cost_limits_cli isc)

# What scripts/sanitize.sh builds for CI's run: the tool and the unit and
# hostile-input programs. Label numeric: the heaviest numerical kernels on
# analytic shapes (Laplacians, WKS, SI-HKS, functional maps), whose test
# programs took a fifth of the sanitizer build; they run in the release
# suite and in `scripts/sanitize.sh --all`, and their code runs under the
# sanitizers in CI through the hostile-input and pipeline tests.
get_property(_sanitize_suite GLOBAL PROPERTY ISC_SANITIZE_SUITE)
add_custom_target(isc_sanitize_suite DEPENDS isc ${_sanitize_suite})

# cmake --install, a consumer built with find_package(isc), the installed
# tool moved and run elsewhere (tests/install/install_test.sh).
if(ISC_INSTALL)
  add_test(NAME Install.ConsumerBuildsAndInstalledToolRunsAnywhere
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${CMAKE_BINARY_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/tmp/install ${PROJECT_VERSION} ${ISC_DATA_DIR}/cgal/man.off)
  set_tests_properties(Install.ConsumerBuildsAndInstalledToolRunsAnywhere PROPERTIES LABELS install TIMEOUT 600 COST 6
                                                                           SKIP_RETURN_CODE 77)
  if(TARGET _isc)  # the Python package too, imported from the moved prefix
    set_tests_properties(Install.ConsumerBuildsAndInstalledToolRunsAnywhere PROPERTIES
      ENVIRONMENT "ISC_PYTHON=${Python_EXECUTABLE};ISC_PYTHON_DIR=${ISC_PYTHON_INSTALL_DIR}")
  endif()
endif()

# The Python package (src/python): each pytest file of tests/python/ a test
# (label python), run by Debian's python3 on build/python; skipped, saying
# why, when NumPy or pytest is missing, or when any of its tests skips for
# want of a package or data (run.py: exit 77).
if(TARGET _isc)
  file(GLOB _python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(file IN LISTS _python_tests)
    get_filename_component(_name ${file} NAME_WE)
    add_test(NAME Python.${_name} COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/run.py ${file}
                                          --basetemp=${CMAKE_CURRENT_BINARY_DIR}/tmp/python-${_name})
    # COST: ctest -j starts the costliest first. Without it (a fresh clone
    # has no timings yet) these, defined last, ran last, test_cli_agreement
    # (20 s) alone on one core for most of that.
    set_tests_properties(Python.${_name} PROPERTIES
      LABELS python TIMEOUT 600 SKIP_RETURN_CODE 77 COST 20
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;ISC_TOOL=$<TARGET_FILE:isc>;ISC_DATA_DIR=${ISC_DATA_DIR};PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()
