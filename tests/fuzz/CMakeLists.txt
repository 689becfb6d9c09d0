# libFuzzer targets (configure with -DISC_FUZZ=ON and clang; scripts/fuzz.sh
# does it). Every isc library is then built with coverage instrumentation
# and AddressSanitizer + UndefinedBehaviorSanitizer (see the top level).

function(isc_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;DEFINES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} isc_warnings)
  target_compile_definitions(${name} PRIVATE ${ARG_DEFINES})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  list(APPEND ISC_FUZZ_TARGETS ${name})
  set(ISC_FUZZ_TARGETS ${ISC_FUZZ_TARGETS} PARENT_SCOPE)
endfunction()

set(ISC_FUZZ_TARGETS "")
set(_formats off ply obj stl)
foreach(i RANGE 3)
  list(GET _formats ${i} format)
  isc_fuzz_target(fuzz_mesh_${format} SOURCES fuzz_mesh.cpp DEPS isc_io isc_mesh DEFINES ISC_FUZZ_FORMAT=${i})
endforeach()
isc_fuzz_target(fuzz_manifest SOURCES fuzz_manifest.cpp DEPS isc_classify)
isc_fuzz_target(fuzz_bank SOURCES fuzz_bank.cpp DEPS isc_classify)
add_custom_target(fuzz_all DEPENDS ${ISC_FUZZ_TARGETS})
