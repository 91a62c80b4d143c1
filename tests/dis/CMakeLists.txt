# Tests of the DIS gateway's DDS-free part (federates/dis, lcac_dis_codec):
# the Entity State PDU against the standard's layout, the geodesy against
# PROJ and the WGS84 axes, dead reckoning against exact motions, and the
# encoder against an independent decoder, open-dis (npm; tests/dis/
# package.json, installed by `npm ci --prefix tests/dis`).  Label: core.
foreach(name IN ITEMS test_dis_pdu test_dis_geodesy test_dis_reckon)
  add_executable(${name} ${name}.c)
  target_link_libraries(${name} PRIVATE lcac_dis_codec PkgConfig::CMOCKA)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS core TIMEOUT 300)
endforeach()

# The entity view's EntityState (federates/entity/entity_state.c) against
# PROJ and the state's own axes: the gateway's geodesy and identity as a
# DDS topic's sample (no DDS used).  Label: core.
add_executable(test_entity_state test_entity_state.c)
target_link_libraries(test_entity_state PRIVATE lcac_entity_state PkgConfig::CMOCKA)
add_test(NAME test_entity_state COMMAND test_entity_state)
set_tests_properties(test_entity_state PROPERTIES LABELS core TIMEOUT 300)

# espdu_send: fixed entity states as PDUs to a loopback UDP port, and as
# JSON lines; check_decoded.sh has open-dis decode them and compares.
add_executable(espdu_send espdu_send.c)
target_compile_definitions(espdu_send PRIVATE _POSIX_C_SOURCE=200809L)
target_link_libraries(espdu_send PRIVATE lcac_dis_codec)
add_test(NAME dis_open_dis_decoder
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_decoded.sh $<TARGET_FILE:espdu_send> 30901)
set_tests_properties(dis_open_dis_decoder PROPERTIES LABELS core TIMEOUT 300)

# The gateway in a lockstep federation (needs DDS: label federation):
# open-dis decodes what lcac-dis sent, dis_check_run holds it against the
# run's rows.
add_executable(dis_check_run dis_check_run.c)
target_compile_definitions(dis_check_run PRIVATE _POSIX_C_SOURCE=200809L)
target_link_libraries(dis_check_run PRIVATE lcac_dis_codec lcac_core)
add_test(NAME federation_dis
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_dis_federation.sh
          $<TARGET_FILE:lcac-federation> $<TARGET_FILE:lcac-sim> $<TARGET_FILE:dis_check_run>)
set_tests_properties(federation_dis PROPERTIES LABELS federation TIMEOUT 600 RUN_SERIAL ON)
