# The `isc` command-line front end: one file per subcommand. Each fills an
# options struct, calls the library and turns exceptions into a one-line
# message and an exit status (1 for errors, 2 for usage errors).
add_executable(isc
  main.cpp
  common.cpp
  progress.cpp
  flag_names.cpp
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
  cmd_evaluate_matches.cpp
  cmd_evaluate_retrieval.cpp
  build_commit.cpp)
target_link_libraries(isc PRIVATE isc::isc CLI11::CLI11 nlohmann_json::nlohmann_json isc_warnings)
# Parsing CLI11, nlohmann-json, OpenCV and Eigen is most of each subcommand's
# compile time: compile the front end as one unity source instead of
# eighteen. It compiles beside the library's sources, which keep the other
# core busy.
set_target_properties(isc PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
set_target_properties(isc PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# `isc --version` names the commit it was built from: a header rewritten at
# every build when (and only when) the checkout's commit or state changes.
set(_commit_header ${CMAKE_CURRENT_BINARY_DIR}/generated/isc_commit.h)
add_custom_target(isc_commit BYPRODUCTS ${_commit_header}
                  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${_commit_header}
                          -P ${PROJECT_SOURCE_DIR}/cmake/isc-commit.cmake
                  COMMENT "" VERBATIM)
add_dependencies(isc isc_commit)
target_include_directories(isc PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
set_source_files_properties(build_commit.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON OBJECT_DEPENDS ${_commit_header})

# The shipped banks: in the build tree beside the tool (BUILD/share/isc/
# templates), installed to PREFIX/share/isc/templates; the tool looks for
# its default bank in both, relative to itself (tools/batch.cpp).
file(GLOB _banks CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/templates/*.iscbank)
foreach(bank IN LISTS _banks)
  get_filename_component(_name ${bank} NAME)
  configure_file(${bank} ${CMAKE_BINARY_DIR}/share/isc/templates/${_name} COPYONLY)
endforeach()
if(ISC_INSTALL)
  include(GNUInstallDirs)
  install(TARGETS isc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES ${_banks} ${PROJECT_SOURCE_DIR}/templates/README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/isc/templates)
endif()
