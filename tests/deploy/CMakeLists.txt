# Tests of the deployment issue (label deploy).  DDS Security (issue 5):
# test_security.sh makes the PKI with deploy/security/make-pki.sh, runs a
# secure lockstep federation and sets rogue participants (rogue.c) on it;
# domains 20..39, partitions sec-PID-..., loopback only.
add_executable(rogue rogue.c)
target_link_libraries(rogue PRIVATE lcac_fedrt)
target_compile_definitions(rogue PRIVATE _POSIX_C_SOURCE=200809L)

add_test(NAME deploy_security
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_security.sh
          ${PROJECT_SOURCE_DIR}/deploy/security/make-pki.sh $<TARGET_FILE:lcac-federation>
          $<TARGET_FILE:lcac-sim> $<TARGET_FILE:rogue>)
set_tests_properties(deploy_security PROPERTIES LABELS deploy TIMEOUT 400 RUN_SERIAL ON)
