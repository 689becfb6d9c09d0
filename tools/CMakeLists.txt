# The `isc` command-line front end: one file per subcommand. Each fills an
# options struct, calls the library and turns exceptions into a one-line
# message and an exit status (1 for errors, 2 for usage errors).
add_executable(isc
  main.cpp
  common.cpp
  cmd_info.cpp
  cmd_simplify.cpp
  cmd_spectrum.cpp
  cmd_hks.cpp
  cmd_describe.cpp
  batch.cpp
  cmd_build_bank.cpp
  cmd_classify.cpp
  cmd_compare_metrics.cpp
  match_common.cpp
  cmd_match.cpp
  cmd_evaluate_matches.cpp)
target_link_libraries(isc PRIVATE isc::isc CLI11::CLI11 nlohmann_json::nlohmann_json isc_warnings)
target_compile_definitions(isc PRIVATE ISC_VERSION="${PROJECT_VERSION}"
                                   ISC_SOURCE_TEMPLATES_DIR="${PROJECT_SOURCE_DIR}/templates")
set_target_properties(isc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
