# Tests of the federation issue: QoS profiles, the object model, the
# federate runtime.  Label: federation.  Each test that talks DDS uses its
# own domain id and partition, on loopback only.
function(lcac_add_fed_test name)
  add_executable(${name} ${ARGN} ${CMAKE_CURRENT_SOURCE_DIR}/fed_fixture.c)
  target_link_libraries(${name} PRIVATE lcac_fedrt lcac_test_fixtures)
  target_compile_definitions(${name} PRIVATE _POSIX_C_SOURCE=200809L
    LCAC_QOS_FILE_PATH="${PROJECT_SOURCE_DIR}/qos/lcac_qos.xml")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS federation TIMEOUT 300
    ENVIRONMENT "CYCLONEDDS_URI=<General><Interfaces><NetworkInterface name=\"lo\"/></Interfaces></General><Discovery><MaxAutoParticipantIndex>32</MaxAutoParticipantIndex></Discovery>")
endfunction()

lcac_add_fed_test(test_qos test_qos.c)
lcac_add_fed_test(test_fom test_fom.c)
lcac_add_fed_test(test_fed_runtime test_fed_runtime.c)
lcac_add_fed_test(test_fed_input test_fed_input.c)
# The snapshots' names, the instructor's book of them, the pruning.
lcac_add_fed_test(test_snapshots test_snapshots.c)
# Samples DDS failed to deserialise, counted from its log.
lcac_add_fed_test(test_fed_ddslog test_fed_ddslog.c)
# Samples held while their writer's status is on its way (fed_hold.h).
lcac_add_fed_test(test_fed_hold test_fed_hold.c)
# The runtime's frame loop, its order and its ends (domain 126).
lcac_add_fed_test(test_fed_frames test_fed_frames.c)
# The range of every field (federates/runtime/fom_ranges.h), and
# idl/README.md's list of them.
lcac_add_fed_test(test_fom_ranges test_fom_ranges.c)
# The entity view's profile: a reader with the default QoS but reliable and
# transient local matches it, late, and gets each craft's last sample;
# the craft's owned topics refuse that reader (domain 165).
lcac_add_fed_test(test_entity_qos test_entity_qos.c)
target_compile_definitions(test_fom_ranges PRIVATE
  LCAC_IDL_README_PATH="${PROJECT_SOURCE_DIR}/idl/README.md")

# The one-command run: lockstep beach equals lcac-sim byte for byte, in
# either start order (federates/launch/lcac_federation.c).
add_test(NAME federation_lockstep_beach
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_federation.sh
          $<TARGET_FILE:lcac-federation> $<TARGET_FILE:lcac-sim>)
set_tests_properties(federation_lockstep_beach PROPERTIES LABELS federation TIMEOUT 600
  RUN_SERIAL ON)

# The two hostings (processes, threads of one lcac-host) give the same run.
add_test(NAME federation_hosting
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_hosting.sh $<TARGET_FILE:lcac-federation>
          $<TARGET_FILE:lcac-sim>)
set_tests_properties(federation_hosting PROPERTIES LABELS federation TIMEOUT 600 RUN_SERIAL ON)

# Late joiners and bad samples (tests/federation/test_late_joiner.sh,
# test_bad_samples.sh): late joiners get the static data through durability;
# a rogue federate's bad samples (inject_bad.c) are refused, counted and
# reported, and change nothing.  Domains 231 and 232, of their own.
add_executable(inject_bad inject_bad.c)
target_link_libraries(inject_bad PRIVATE lcac_fedrt)
target_compile_definitions(inject_bad PRIVATE _POSIX_C_SOURCE=200809L)

add_test(NAME federation_late_joiner
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_late_joiner.sh
          $<TARGET_FILE:lcac-federation> $<TARGET_FILE:lcac-sim>)
set_tests_properties(federation_late_joiner PROPERTIES LABELS federation TIMEOUT 600
  RUN_SERIAL ON)
# A participant outside the federation writing every bad case on every
# topic of a running exercise (test_foreign_writer.sh).
idlc_generate(TARGET forged_idl_gen FILES ${CMAKE_CURRENT_SOURCE_DIR}/forged.idl
  WARNINGS no-implicit-extensibility)
add_executable(foreign_writer foreign_writer.c)
target_link_libraries(foreign_writer PRIVATE lcac_fedrt forged_idl_gen)
target_compile_definitions(foreign_writer PRIVATE _POSIX_C_SOURCE=200809L)
add_test(NAME federation_foreign_writer
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_foreign_writer.sh
          $<TARGET_FILE:lcac-federation> $<TARGET_FILE:lcac-sim> $<TARGET_FILE:foreign_writer>)
set_tests_properties(federation_foreign_writer PROPERTIES LABELS federation TIMEOUT 600)

# Every federate of a hover under valgrind: no error in any (the sanitizer
# build runs AddressSanitizer instead, which valgrind cannot host).
if(NOT LCAC_SANITIZE)
  add_test(NAME federation_valgrind
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_valgrind.sh $<TARGET_FILE:lcac-federation>
            $<TARGET_FILE:lcac-sim> $<TARGET_FILE_DIR:lcac-overland>)
  set_tests_properties(federation_valgrind PROPERTIES LABELS federation TIMEOUT 900)
endif()

add_test(NAME federation_bad_samples
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_bad_samples.sh
          $<TARGET_FILE:lcac-federation> $<TARGET_FILE:lcac-sim> $<TARGET_FILE:inject_bad>)
set_tests_properties(federation_bad_samples PROPERTIES LABELS federation TIMEOUT 600
  RUN_SERIAL ON)

# freeze holds the state exactly, reset
# returns to the initial conditions (the instructor's timeline of
# tests/federation/data/freeze_reset.yaml).  Domain 118, its own.
add_test(NAME federation_freeze_reset
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_freeze_reset.sh $<TARGET_FILE:lcac-federation>
          $<TARGET_FILE:lcac-sim> ${CMAKE_CURRENT_SOURCE_DIR}/data/freeze_reset.yaml
          $<TARGET_FILE:lcac-instructor>)
set_tests_properties(federation_freeze_reset PROPERTIES LABELS federation TIMEOUT 600
  RUN_SERIAL ON)

# 20 s in real time (domain 119, its own).
add_test(NAME federation_realtime
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_realtime.sh $<TARGET_FILE:lcac-federation>
          $<TARGET_FILE:lcac-sim>)
set_tests_properties(federation_realtime PROPERTIES LABELS federation TIMEOUT 300 RUN_SERIAL ON)

# the overland federate's --solver reference equals lcac-sim's (domain 116).
add_test(NAME federation_reference_solver
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_solver.sh $<TARGET_FILE:lcac-federation>
          $<TARGET_FILE:lcac-sim>)
set_tests_properties(federation_reference_solver PROPERTIES LABELS federation TIMEOUT 300
  RUN_SERIAL ON)

# Leaving the terrain database ends the run clearly (domain 137).
add_test(NAME federation_database_edge
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_edge.sh $<TARGET_FILE:lcac-federation>
          $<TARGET_FILE:lcac-sim>)
set_tests_properties(federation_database_edge PROPERTIES LABELS federation TIMEOUT 300
  RUN_SERIAL ON)

# faults: a stalled federate (SIGSTOP) is reported and waited for,
# and a stall past the timeout ends the run with a clear message (domain 115).
add_test(NAME federation_stall
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_stall.sh $<TARGET_FILE:lcac-federation>
          $<TARGET_FILE:lcac-sim>)
set_tests_properties(federation_stall PROPERTIES LABELS federation TIMEOUT 300 RUN_SERIAL ON)

# faults: a hot standby overland takes over when the primary is
# killed with SIGKILL, and the lockstep CSV is unchanged (domain 114).
add_test(NAME federation_standby
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_standby.sh $<TARGET_FILE:lcac-federation>
          $<TARGET_FILE:lcac-sim>)
set_tests_properties(federation_standby PROPERTIES LABELS federation TIMEOUT 300 RUN_SERIAL ON)

# save and restore: the run from the restore repeats the run from
# the save byte for byte (domain 113).
add_test(NAME federation_save_restore
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_save_restore.sh $<TARGET_FILE:lcac-federation>
          $<TARGET_FILE:lcac-sim> ${CMAKE_CURRENT_SOURCE_DIR}/data/save_restore.yaml
          $<TARGET_FILE:lcac-instructor>)
set_tests_properties(federation_save_restore PROPERTIES LABELS federation TIMEOUT 600 RUN_SERIAL ON)

# "Many craft": lockstep beach with --craft-count 3 (one process
# per role, each running the three craft): every craft's CSV equals
# lcac-sim's byte for byte; --craft-count 1 unchanged.  Domain 127.
add_test(NAME federation_fleet
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_fleet.sh $<TARGET_FILE:lcac-federation>
          $<TARGET_FILE:lcac-sim> $<TARGET_FILE:lcac-motion>)
set_tests_properties(federation_fleet PROPERTIES LABELS federation TIMEOUT 900 RUN_SERIAL ON)

# lcac-federation checks every file the run names before it starts a
# federate: a bad terrain database, scenario or feature file is refused at
# once, with its file and line, and nothing is started.
add_test(NAME federation_launch_files
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_launch_files.sh $<TARGET_FILE:lcac-federation>
          ${LCAC_DEPLOY_DIR} ${PROJECT_BINARY_DIR}/core/terrain/beach.ltdb)
set_tests_properties(federation_launch_files PROPERTIES LABELS federation TIMEOUT 120)

# lcac-federation --duration S: every federate runs S seconds and the
# lockstep trajectory equals lcac-sim --duration S's byte for byte; the
# run's logs are in the one format (docs/operations.md), Cyclone's lines
# too, with no '\r', and --log-level filters them.
add_test(NAME federation_duration_logs
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_ops_logs.sh $<TARGET_FILE:lcac-federation>
          $<TARGET_FILE:lcac-sim> $<TARGET_FILE:lcac-csvdiff>)
set_tests_properties(federation_duration_logs PROPERTIES LABELS federation TIMEOUT 300
  RUN_SERIAL ON)

# The plots of a run: the trajectory on the terrain map, heave and gap,
# speed and heading, forces, pressures, attitude; titled with the run; the
# track inside the map's window (tests/federation/test_plots.sh, domain 229).
add_test(NAME federation_plots
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_plots.sh $<TARGET_FILE:lcac-federation>
          ${CMAKE_CURRENT_SOURCE_DIR}/data/plots_beach.yaml)
set_tests_properties(federation_plots PROPERTIES LABELS federation TIMEOUT 300 RUN_SERIAL ON)

# The entity view: a Cyclone reader with the default QoS but reliable and
# transient local, started late in a real-time run with --entity-view,
# matches and reads every craft's EntityState, each sample agreeing with
# the run's CSV row of its tick (domains 161, 162).
add_executable(entity_reader entity_reader.c)
target_compile_definitions(entity_reader PRIVATE _POSIX_C_SOURCE=200809L)
target_link_libraries(entity_reader PRIVATE lcac_fedrt)
add_executable(entity_check entity_check.c)
target_link_libraries(entity_check PRIVATE lcac_entity_state)
add_test(NAME federation_entity_view
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_entity_view.sh $<TARGET_FILE:lcac-federation>
          $<TARGET_FILE:entity_check> cyclone $<TARGET_FILE:entity_reader> 161)
set_tests_properties(federation_entity_view PROPERTIES LABELS federation TIMEOUT 300 RUN_SERIAL ON)

# A rewind to the latest snapshot at or before a run time, in lockstep from
# the timeline and in real time from the console; the snapshots kept
# (domain 131).
add_test(NAME federation_rewind
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_rewind.sh $<TARGET_FILE:lcac-federation>
          $<TARGET_FILE:lcac-sim> ${CMAKE_CURRENT_SOURCE_DIR}/data/rewind.yaml
          $<TARGET_FILE:lcac-instructor>)
set_tests_properties(federation_rewind PROPERTIES LABELS federation TIMEOUT 600 RUN_SERIAL ON)
