# tests/deploy: deployment tests (label deploy).  Several engineers add
# tests here: keep each in its own marked block.

# ---- issue 5, another vendor's DDS (tests/deploy/interop/, test_interop.sh) ----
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
endif()
# ---- end: another vendor's DDS ----
