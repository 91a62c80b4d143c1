# Fuzzing every file format for a bounded run (libFuzzer, clang only): the
# terrain database, the feature file and the scenario file.  The parser's
# own sources are compiled into each target so libFuzzer sees their
# coverage.  Label: terrain.  Each run is bounded by -max_total_time.
if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
  message(STATUS "fuzz targets need clang's libFuzzer: skipped with ${CMAKE_C_COMPILER_ID}")
  return()
endif()

set(LCAC_SRC ${PROJECT_SOURCE_DIR}/core/src)
set(LCAC_CFG ${PROJECT_SOURCE_DIR}/core/config)
set(LCAC_FUZZ_SECONDS 20 CACHE STRING "seconds each fuzz test runs")

function(lcac_add_fuzz name seeds)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/core/include ${LCAC_CFG})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE PkgConfig::YAML m)
  add_test(NAME ${name}
    COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
            bash ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.sh $<TARGET_FILE:${name}> ${LCAC_FUZZ_SECONDS}
            ${seeds})
  set_tests_properties(${name} PROPERTIES LABELS terrain TIMEOUT 300 RUN_SERIAL ON)
endfunction()

lcac_add_fuzz(fuzz_terrain "${PROJECT_BINARY_DIR}/core/terrain"
  fuzz_terrain.c ${LCAC_SRC}/terrain.c ${LCAC_SRC}/terrain_file.c ${LCAC_SRC}/text_file.c)
lcac_add_fuzz(fuzz_features "${PROJECT_SOURCE_DIR}/deploy/terrain"
  fuzz_features.c ${LCAC_SRC}/feature_db.c ${LCAC_SRC}/feature_file.c ${LCAC_SRC}/terrain.c
  ${LCAC_SRC}/terrain_file.c ${LCAC_SRC}/text_file.c)
lcac_add_fuzz(fuzz_scenario "${PROJECT_SOURCE_DIR}/deploy/scenarios"
  fuzz_scenario.c ${LCAC_CFG}/yaml_doc.c ${LCAC_CFG}/config_scenario.c ${LCAC_CFG}/config_craft.c
  ${LCAC_CFG}/config_types.c ${LCAC_CFG}/scenario.c ${LCAC_SRC}/terrain_analytic.c
  ${LCAC_SRC}/craft.c ${LCAC_SRC}/text_file.c)
