# tests/deploy: deployment tests (label deploy), each subject in its own block.

# ---- deploy/ and "Several hosts" (tests/deploy/test_*.sh of the
# deploy engineer): label deploy.  Domains 40..44, each test its own, and
# exercises named after the test and its pid.
# The manifest reader's every error, with file and line; --help; --check.
add_test(NAME deploy_manifest
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_manifest.sh $<TARGET_FILE:lcac-deploy>
          ${PROJECT_SOURCE_DIR}/deploy)
set_tests_properties(deploy_manifest PROPERTIES LABELS deploy TIMEOUT 120)
# One host through lcac-deploy (loopback.xml): lcac-sim's CSV; SIGTERM passed
# on to the federates, each exit reported.  Domains 43 and 44.
add_test(NAME deploy_local
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_deploy_local.sh $<TARGET_FILE:lcac-deploy>
          $<TARGET_FILE:lcac-sim> ${PROJECT_SOURCE_DIR}/deploy)
set_tests_properties(deploy_local PROPERTIES LABELS deploy TIMEOUT 300 RUN_SERIAL ON)
# Three hosts in network namespaces (needs root; skipped, exit 77, without):
# clean, 5% transmit loss and unicast discovery, each lcac-sim's CSV byte
# for byte.  Domains 40..42.
add_test(NAME deploy_netns
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_netns.sh $<TARGET_FILE:lcac-deploy>
          $<TARGET_FILE:lcac-sim> ${PROJECT_SOURCE_DIR}/deploy)
set_tests_properties(deploy_netns PROPERTIES LABELS deploy TIMEOUT 1200 RUN_SERIAL ON
  SKIP_RETURN_CODE 77)
# ---- end of the deploy engineer's block

# DDS Security (deploy/security/), its own file.
include(${CMAKE_CURRENT_SOURCE_DIR}/security.cmake)

# ---- another vendor's DDS (tests/deploy/interop/, test_interop.sh) ----
add_subdirectory(interop)
if(TARGET lcac-fastdds-pilot)
add_test(NAME deploy_interop
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_interop.sh $<TARGET_FILE:lcac-federation>
          $<TARGET_FILE:lcac-sim> $<TARGET_FILE:lcac-fastdds-pilot>)
set_tests_properties(deploy_interop PROPERTIES LABELS deploy TIMEOUT 420 RUN_SERIAL ON)
add_test(NAME deploy_interop_pair
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/interop/test_interop_pair.sh
          $<TARGET_FILE:lcac-fastdds-pilot> $<TARGET_FILE:interop_standin>)
set_tests_properties(deploy_interop_pair PROPERTIES LABELS deploy TIMEOUT 300 RUN_SERIAL ON)
# The entity view read by Fast DDS with its default DataReader QoS but
# reliable and transient local (tests/federation/test_entity_view.sh,
# domains 163, 164).
add_test(NAME deploy_interop_entity
  COMMAND bash ${PROJECT_SOURCE_DIR}/tests/federation/test_entity_view.sh
          $<TARGET_FILE:lcac-federation> $<TARGET_FILE:entity_check> fastdds
          $<TARGET_FILE:lcac-fastdds-entity-reader> 163)
set_tests_properties(deploy_interop_entity PROPERTIES LABELS deploy TIMEOUT 300 RUN_SERIAL ON)
endif()
# ---- end: another vendor's DDS ----

# ---- faults: a killed media federate restarted with --rejoin catches
# up (test_rejoin.sh, federates/runtime/fed_rejoin.h); domains 121 and 122.
add_test(NAME deploy_rejoin
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_rejoin.sh $<TARGET_FILE:lcac-federation>
          $<TARGET_FILE:lcac-sim> $<TARGET_FILE_DIR:lcac-media>)
set_tests_properties(deploy_rejoin PROPERTIES LABELS deploy TIMEOUT 600 RUN_SERIAL ON)
# ---- end: rejoin ----

# ---- faults: a hot standby's takeover in real time within two frames
# (fed_standby.h): the primary overland, then the primary motion, killed with
# SIGKILL mid-hover; the frames whose consumer went on without their output
# counted from the recording.  Domain 123 (124: test_fed_runtime's status checks).
add_test(NAME deploy_standby_realtime
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_standby_realtime.sh $<TARGET_FILE:lcac-federation>)
set_tests_properties(deploy_standby_realtime PROPERTIES LABELS deploy TIMEOUT 300 RUN_SERIAL ON)
