# Included by federates/CMakeLists.txt, so the programs land beside the
# federate programs in build/federates/, where they look for them.

# The child-process supervision lcac-federation and lcac-deploy share
# (child.h): start, reap, stop.
add_library(lcac_launch_child STATIC launch/child.c)
target_include_directories(lcac_launch_child PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/launch)
target_compile_definitions(lcac_launch_child PRIVATE _POSIX_C_SOURCE=200809L)
target_link_libraries(lcac_launch_child PUBLIC lcac_fed_base PRIVATE lcac_data_dir)

# lcac-federation: the one-command run (lcac_federation.c; its command line
# fedl_args.c, its federates fedl_federate.c, its summary fedl_summary.c,
# its plots fedl_plot*.c, drawn on lcac-terrain's map of the ground).
add_executable(lcac-federation launch/lcac_federation.c launch/fedl_args.c
  launch/fedl_federate.c launch/fedl_summary.c launch/cpu_plan.c launch/fedl_plots.c
  launch/fedl_plot_track.c launch/fedl_plot_data.c launch/fedl_plot_footprints.c
  launch/fedl_plot_script.c launch/fedl_plot_csv.c)
target_compile_definitions(lcac-federation PRIVATE _POSIX_C_SOURCE=200809L)
# lcac_fed_recorder: the summary counts the recording's refused samples.
target_link_libraries(lcac-federation PRIVATE lcac_fedrt lcac_world lcac_fed_recorder
  lcac_launch_child lcac_version lcac_terrain_gen)
install(TARGETS lcac-federation)

# lcac-host: several federates as threads of one process (lcac_host.c).
add_executable(lcac-host launch/lcac_host.c launch/cpu_plan.c)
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

# lcac-deploy: one host's share of a federation manifest (deploy/;
# lcac_deploy.c, deploy_manifest.c).  The manifest is read with core/config's
# strict YAML layer (yaml_doc.h, private to core/config, hence the include
# path) so its errors read like the other configuration files'.
add_executable(lcac-deploy launch/lcac_deploy.c launch/deploy_manifest.c)
target_include_directories(lcac-deploy PRIVATE ${PROJECT_SOURCE_DIR}/core/config)
target_compile_definitions(lcac-deploy PRIVATE _POSIX_C_SOURCE=200809L _DEFAULT_SOURCE)
# lcac_world: the scenario and everything it names are checked before any
# federate starts (core/world/run_files.h).
target_link_libraries(lcac-deploy PRIVATE lcac_config lcac_world lcac_fed_base lcac_launch_child
  lcac_version)
install(TARGETS lcac-deploy)
