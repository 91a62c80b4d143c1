# Tests: cmocka programs run by ctest, labelled by area (core, terrain,
# federation, deploy).  Each test is its own executable so a crash in one
# names itself.
set(LCAC_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR})

add_library(lcac_test_fixtures STATIC core/fixtures.c)
target_link_libraries(lcac_test_fixtures PUBLIC lcac_simlib PkgConfig::CMOCKA)

function(lcac_add_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE lcac_test_fixtures)
  target_compile_definitions(${name} PRIVATE _POSIX_C_SOURCE=200809L
    LCAC_DEPLOY_DIR="${LCAC_DEPLOY_DIR}" LCAC_TEST_DATA_DIR="${LCAC_TEST_DATA_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS ${label} TIMEOUT 300)
endfunction()

lcac_add_test(test_geometry core core/test_geometry.c)
lcac_add_test(test_escape core core/test_escape.c)
lcac_add_test(test_cushion core core/test_cushion.c)
lcac_add_test(test_hover core core/test_hover.c)
lcac_add_test(test_coupled core core/test_coupled.c)
lcac_add_test(test_motion core core/test_motion.c)
lcac_add_test(test_propulsion core core/test_propulsion.c)
lcac_add_test(test_propeller core core/test_propeller.c)
lcac_add_test(test_resistance core core/test_resistance.c)
lcac_add_test(test_terminal core core/test_terminal.c)
lcac_add_test(test_terrain_analytic core core/test_terrain_analytic.c)
lcac_add_test(test_config core core/test_config.c)
lcac_add_test(test_sim core core/test_sim.c)
lcac_add_test(test_sweep core core/test_sweep.c)

add_subdirectory(bench)
# The reference pressure solver's oracles and the fidelity bounds (the
# study's runs are shared with bench_fidelity).
lcac_add_test(test_reference core core/test_reference.c)
target_link_libraries(test_reference PRIVATE lcac_fidelity)
# The real-time scheme against the coupled reference (bench_fidelity's
# first section, bounded).
lcac_add_test(test_fidelity_coupled core core/test_fidelity_coupled.c)
target_link_libraries(test_fidelity_coupled PRIVATE lcac_fidelity)
target_link_libraries(test_coupled PRIVATE lcac_fidelity) # its mode fit (heave_fit.h)
# The terrain feedback's 15 points against all 25: the cushion no rougher.
lcac_add_test(test_roughness core core/test_roughness.c)
target_link_libraries(test_roughness PRIVATE lcac_fidelity)

# Reference runs (tests/reference/): each built-in scenario run by lcac-sim
# and compared with the rows kept in tests/reference/NAME.csv by
# lcac-csvdiff; update.sh regenerates them on a deliberate change.
add_executable(lcac-csvdiff tools/csvdiff.c)
target_link_libraries(lcac-csvdiff PRIVATE lcac_version m)
add_test(NAME csvdiff_selftest
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tools/csvdiff_selftest.sh $<TARGET_FILE:lcac-csvdiff>
          ${CMAKE_CURRENT_SOURCE_DIR}/reference/hover.csv)
set_tests_properties(csvdiff_selftest PROPERTIES LABELS core TIMEOUT 300)
foreach(scenario IN ITEMS hover liftoff bump ditch slope run beach valley roll)
  add_test(NAME reference_${scenario}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/reference/check.sh $<TARGET_FILE:lcac-sim>
            $<TARGET_FILE:lcac-csvdiff> ${scenario})
  set_tests_properties(reference_${scenario} PROPERTIES LABELS core TIMEOUT 300)
endforeach()

# Every error a user of lcac-sim can make: a message naming file, line, key.
add_test(NAME cli_errors
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.sh $<TARGET_FILE:lcac-sim>)
set_tests_properties(cli_errors PROPERTIES LABELS core TIMEOUT 300)

# Every program's --version: one line with the project's version and the
# git revision of this source; --help lists it.  A new program goes here.
add_test(NAME cli_version
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_version.sh ${PROJECT_SOURCE_DIR}
          $<TARGET_FILE:lcac-sim> $<TARGET_FILE:lcac-terrain>
          $<TARGET_FILE:lcac-scenario> $<TARGET_FILE:lcac-weight> $<TARGET_FILE:lcac-visual>
          $<TARGET_FILE:lcac-media> $<TARGET_FILE:lcac-propulsion> $<TARGET_FILE:lcac-overland>
          $<TARGET_FILE:lcac-motion> $<TARGET_FILE:lcac-recorder> $<TARGET_FILE:lcac-dis>
          $<TARGET_FILE:lcac-entity> $<TARGET_FILE:lcac-replay>
          $<TARGET_FILE:lcac-federation> $<TARGET_FILE:lcac-host>
          $<TARGET_FILE:lcac-instructor> $<TARGET_FILE:lcac-deploy>
          $<TARGET_FILE:lcac-csvdiff>)
set_tests_properties(cli_version PROPERTIES LABELS core TIMEOUT 300)

# The operations conventions every program shares (docs/operations.md): an
# unknown option in one wording with exit 2, bad values refused, the exit
# statuses in every --help, a file that does not load exiting 3.
add_test(NAME cli_ops
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_ops.sh
          $<TARGET_FILE:lcac-sim> $<TARGET_FILE:lcac-terrain>
          $<TARGET_FILE:lcac-scenario> $<TARGET_FILE:lcac-weight> $<TARGET_FILE:lcac-visual>
          $<TARGET_FILE:lcac-media> $<TARGET_FILE:lcac-propulsion> $<TARGET_FILE:lcac-overland>
          $<TARGET_FILE:lcac-motion> $<TARGET_FILE:lcac-recorder> $<TARGET_FILE:lcac-dis>
          $<TARGET_FILE:lcac-entity>
          $<TARGET_FILE:lcac-federation> $<TARGET_FILE:lcac-host>
          $<TARGET_FILE:lcac-instructor> $<TARGET_FILE:lcac-deploy>)
set_tests_properties(cli_ops PROPERTIES LABELS core TIMEOUT 300)
add_subdirectory(terrain)
add_subdirectory(federation)
add_subdirectory(fuzz)
add_subdirectory(deploy)
add_subdirectory(dis)
add_subdirectory(replay)

# What `cmake --install` and CPack's .deb lay out, and that the installed
# tree, moved or unpacked, runs with the source and build trees hidden.
add_test(NAME install_relocatable
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/test_install.sh ${PROJECT_BINARY_DIR}
          ${PROJECT_SOURCE_DIR} ${CMAKE_C_COMPILER}
          "$<$<BOOL:${LCAC_SANITIZE}>:-fsanitize=address,undefined>")
set_tests_properties(install_relocatable PROPERTIES LABELS install TIMEOUT 900)
