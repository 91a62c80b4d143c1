# Benchmarks: programs that print figures, never pass/fail tests.
# Run them with `cmake --build build --target bench` (see README.md).
add_executable(bench_core bench_core.c)
target_link_libraries(bench_core PRIVATE lcac_simlib)
target_compile_definitions(bench_core PRIVATE _POSIX_C_SOURCE=200809L)

add_executable(bench_terrain bench_terrain.c)
target_link_libraries(bench_terrain PRIVATE lcac_simlib lcac_terrain_gen)
target_compile_definitions(bench_terrain PRIVATE _POSIX_C_SOURCE=200809L)

# The fidelity study: real-time pressure scheme against the CVODE reference.
# fidelity.c is shared with tests/core/test_reference.c.
add_library(lcac_fidelity STATIC fidelity.c)
target_include_directories(lcac_fidelity PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lcac_fidelity PUBLIC lcac_simlib)
target_compile_definitions(lcac_fidelity PRIVATE _POSIX_C_SOURCE=200809L)
add_executable(bench_fidelity bench_fidelity.c)
target_link_libraries(bench_fidelity PRIVATE lcac_fidelity)

add_custom_target(bench COMMAND bench_core COMMAND bench_terrain COMMAND bench_fidelity
  DEPENDS bench_core bench_terrain bench_fidelity USES_TERMINAL)
