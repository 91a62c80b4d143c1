# lcac-federation: the one-command run (federates/launch/lcac_federation.c).
# Included by federates/CMakeLists.txt, so the program lands beside the
# federate programs in build/federates/, where it looks for them.
add_executable(lcac-federation launch/lcac_federation.c)
target_compile_definitions(lcac-federation PRIVATE _POSIX_C_SOURCE=200809L)
target_link_libraries(lcac-federation PRIVATE lcac_fedrt lcac_simlib)
install(TARGETS lcac-federation)

# lcac-host: several federates as threads of one process (lcac_host.c).
add_executable(lcac-host launch/lcac_host.c)
target_compile_definitions(lcac-host PRIVATE _POSIX_C_SOURCE=200809L)
target_link_libraries(lcac-host PRIVATE lcac_fed_scenario lcac_fed_weight lcac_fed_visual
  lcac_fed_media lcac_fed_propulsion lcac_fed_overland lcac_fed_motion lcac_fed_recorder
  Threads::Threads)
install(TARGETS lcac-host)

# lcac-instructor: the instructor's console (lcac_instructor.c).
add_executable(lcac-instructor launch/lcac_instructor.c)
target_compile_definitions(lcac-instructor PRIVATE _POSIX_C_SOURCE=200809L)
target_link_libraries(lcac-instructor PRIVATE lcac_fedrt)
install(TARGETS lcac-instructor)
