find_package(GTest REQUIRED)
include(GoogleTest)

# One test program per stage, mirroring src/isc/ (test_<stage>, its sources
# the stage folder's *_test.cpp), compiled as one unity source: the headers,
# GoogleTest's and Eigen's templates and the inline code the files of a stage
# share are parsed, instantiated and generated once, not once per file, and
# a dozen programs link and list their tests instead of fifty. A file's
# helpers stay in its own anonymous namespace; names two files of a stage
# both define there must differ. Data locations are fixed at configure time;
# tests that need absent data skip with a message.
# Labels (ctest -L): unit (a library concept), numeric (the heaviest
# numerical kernels on analytic shapes, a program of their own per stage),
# cli (the isc tool end to end), hostile (malformed input and faults through
# the tool), install, python. The sanitizer run (scripts/sanitize.sh) takes
# unit and hostile.
# What every test program compiles with. The test programs mostly call the
# library, which keeps the build's optimization; their own code at -Og
# (optimized, but without the costly passes) compiles in 0.6 to 0.85 of the
# CPU time of -O1 (test_classify 10.8 s to 7.6 s, test_descriptor 12.2 s to
# 10.3 s), a third of -O3's, and the test programs are half of every
# build's compile time.
function(isc_test_flags name)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE GTest::gtest isc_warnings)
  # -Og: see above. GCC's maybe-uninitialized analysis reports Eigen's own
  # copies (DenseStorage) once several files' code inlines together in one
  # unity source: a false alarm that the library's -O3 build does not give.
  target_compile_options(${name} PRIVATE -Og -Wno-maybe-uninitialized)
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

# isc_test(NAME SOURCES ... [DEPS ...] [LABEL unit|numeric|cli|hostile] [TOOL]):
# a test program of one unity source; TOOL: its tests run the isc tool, so
# building it builds the tool first.
function(isc_test name)
  cmake_parse_arguments(ARG "TOOL" "LABEL" "SOURCES;DEPS" ${ARGN})
  if(NOT ARG_LABEL)
    set(ARG_LABEL unit)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  set_property(GLOBAL APPEND PROPERTY ISC_TEST_SOURCES ${ARG_SOURCES})
  isc_test_flags(${name})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest_main)
  target_precompile_headers(${name} REUSE_FROM isc_test_pch)
  set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  if(ARG_TOOL)
    add_dependencies(${name} isc)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS ${ARG_LABEL})
  if(ARG_LABEL MATCHES "^(unit|hostile)$")
    set_property(GLOBAL APPEND PROPERTY ISC_SANITIZE_SUITE ${name})
  endif()
endfunction()
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/tmp)

isc_test(test_core DEPS isc_core isc_classify isc_correspondence SOURCES
  core/atomic_file_test.cpp core/cancel_test.cpp core/interrupt_test.cpp core/mesh_test.cpp core/parallel_test.cpp
  core/parameter_test.cpp)
isc_test(test_io DEPS isc_io isc_classify SOURCES io/manifest_test.cpp io/mesh_io_test.cpp)
isc_test(test_mesh DEPS isc_mesh isc_io SOURCES mesh/intake_test.cpp mesh/mesh_check_test.cpp mesh/resample_test.cpp)
isc_test(test_spectral DEPS isc_spectral isc_mesh isc_io SOURCES
  spectral/hks_test.cpp spectral/mesh_hks_test.cpp spectral/pipeline_test.cpp spectral/spectrum_test.cpp)
isc_test(test_spectral_numeric LABEL numeric DEPS isc_spectral isc_mesh isc_io SOURCES
  spectral/laplacian_test.cpp spectral/sihks_test.cpp spectral/wks_test.cpp)
isc_test(test_geodesic DEPS isc_geodesic isc_mesh isc_io SOURCES geodesic/geodesic_test.cpp geodesic/sampling_test.cpp)
isc_test(test_descriptor DEPS isc_descriptor isc_classify isc_report isc_mesh isc_io SOURCES
  descriptor/assignment_test.cpp descriptor/chart_test.cpp descriptor/describe_file_test.cpp
  descriptor/descriptor_cache_test.cpp descriptor/descriptor_test.cpp descriptor/global_descriptor_test.cpp
  descriptor/point_cost_test.cpp)
isc_test(test_report DEPS isc_report SOURCES report/colormap_test.cpp report/curve_plot_test.cpp report/plot_test.cpp)
isc_test(test_classify DEPS isc_classify ZLIB::ZLIB SOURCES
  classify/bank_binary_test.cpp classify/distance_test.cpp classify/e_measure_depth_test.cpp
  classify/fused_distance_test.cpp classify/matching_test.cpp classify/retrieval_test.cpp
  classify/template_bank_test.cpp classify/template_products_test.cpp)
isc_test(test_fmap_numeric LABEL numeric DEPS isc_correspondence SOURCES fmap/functional_map_test.cpp)
isc_test(test_correspondence DEPS isc_correspondence isc_mesh isc_io SOURCES
  correspondence/correspondence_test.cpp correspondence/evaluation_test.cpp)
isc_test(test_pipeline DEPS isc_pipeline SOURCES
  pipeline/bank_assembly_test.cpp pipeline/bank_conformance_test.cpp pipeline/describe_batch_test.cpp
  pipeline/match_evaluation_test.cpp pipeline/output_check_test.cpp pipeline/scoring_test.cpp)
isc_test(test_cli LABEL cli TOOL DEPS isc_io isc_report isc_classify nlohmann_json::nlohmann_json SOURCES
  cli/bank_cli_test.cpp cli/cache_cli_test.cpp cli/cli_test.cpp cli/cost_limits_test.cpp
  cli/determinism_cli_test.cpp cli/match_cli_test.cpp cli/parameters_cli_test.cpp cli/promises_cli_test.cpp
  cli/retrieval_cli_test.cpp)
isc_test(test_hostile LABEL hostile TOOL DEPS isc_io isc_classify ZLIB::ZLIB SOURCES
  cli/hostile_input_test.cpp cli/output_safety_test.cpp)

# Every *_test.cpp of the stage folders is in a program: a file left out
# would pass by never running.
get_property(_registered GLOBAL PROPERTY ISC_TEST_SOURCES)
file(GLOB_RECURSE _test_files RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS *_test.cpp)
list(FILTER _test_files EXCLUDE REGEX "^(fuzz|install)/")
foreach(file IN LISTS _test_files)
  if(NOT file IN_LIST _registered)
    message(FATAL_ERROR "tests/${file} is in no test program: add it to its stage's isc_test() in tests/CMakeLists.txt")
  endif()
endforeach()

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
