# DDS Security, included by tests/deploy/CMakeLists.txt: the PKI
# made by deploy/security/make-pki.sh, a secure lockstep federation and
# rogue participants (rogue.c) set on it (test_security.sh); label deploy,
# domains 20..39, partitions sec-PID-..., loopback only.
add_executable(rogue rogue.c)
target_link_libraries(rogue PRIVATE lcac_fedrt)
target_compile_definitions(rogue PRIVATE _POSIX_C_SOURCE=200809L)

add_test(NAME deploy_security
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_security.sh
          ${PROJECT_SOURCE_DIR}/deploy/security/make-pki.sh $<TARGET_FILE:lcac-federation>
          $<TARGET_FILE:lcac-sim> $<TARGET_FILE:rogue>)
set_tests_properties(deploy_security PROPERTIES LABELS deploy TIMEOUT 400 RUN_SERIAL ON)
