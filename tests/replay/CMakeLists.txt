# Tests of the replay (lcac-replay, federates/replay/): a lockstep run
# replayed, its trajectory and its DIS PDUs byte for byte the live run's;
# the paces against the wall clock; pause, resume and seek by requests; the
# recordings refused.  Label: federation (DDS on loopback; domains 171 to
# 176, a partition per run, UDP ports 30921 and 30922).
add_executable(replay_request replay_request.c)
target_link_libraries(replay_request PRIVATE lcac_fedrt)
target_compile_definitions(replay_request PRIVATE _POSIX_C_SOURCE=200809L)

add_test(NAME federation_replay
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_replay.sh $<TARGET_FILE:lcac-federation>
          $<TARGET_FILE:lcac-replay> $<TARGET_FILE:replay_request>)
set_tests_properties(federation_replay PROPERTIES LABELS federation TIMEOUT 600 RUN_SERIAL ON)

add_test(NAME federation_replay_refusals
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_replay_refusals.sh $<TARGET_FILE:lcac-federation>
          $<TARGET_FILE:lcac-replay> $<TARGET_FILE:lcac-recorder>)
set_tests_properties(federation_replay_refusals PROPERTIES LABELS federation TIMEOUT 300)
