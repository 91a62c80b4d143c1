# Tests of the deployment issues (label deploy), one included file per
# subject so each keeps its own rules.
include(${CMAKE_CURRENT_SOURCE_DIR}/security.cmake)
