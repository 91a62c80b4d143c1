# core/: the models, pure C11, no DDS.
#   lcac_core    the overland cushion model, motion, fans, weight, trim (no I/O)
#   lcac_config  the craft, terrain-type and scenario files (libyaml)
#   lcac_world   what a run loads: those files (or the built-in copies), the
#                ground, the schedule's constants (lcac-sim and the federates)
#   lcac_simlib  the offline executive that lcac-sim and the tests run
#   lcac_version every program's --version (version/)
#   lcac_data_dir where the installed data is (data_dir/)
#   lcac_cli     the log line, the usage error, the exit codes (cli/)
add_subdirectory(version)

# lcac_data_dir: where the installed data is, found from the program's
# own location (lcac/data_dir.h)
add_library(lcac_data_dir STATIC data_dir/data_dir.c)
target_include_directories(lcac_data_dir PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(lcac_data_dir PRIVATE _XOPEN_SOURCE=700) # realpath

# lcac_cli: what every program shares on its command line and in its log:
# the log line (lcac/log.h), the usage error and the exit codes
# (lcac/exit_codes.h)
add_library(lcac_cli STATIC cli/log.c cli/usage.c)
target_include_directories(lcac_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_definitions(lcac_cli PRIVATE _POSIX_C_SOURCE=200809L) # gmtime_r, clock_gettime

add_library(lcac_core STATIC
  src/state.c
  src/craft.c
  src/geometry.c
  src/feature_geometry.c
  src/escape.c
  src/volume.c
  src/flows.c
  src/pressure.c
  src/pressure_reference.c
  src/solver.c
  src/forces.c
  src/resistance.c
  src/cushion.c
  src/cushion_substeps.c
  src/coupled.c
  src/cvode_shared.c
  src/overland_input.c
  src/motion.c
  src/weight.c
  src/propulsion.c
  src/propeller.c
  src/rudder.c
  src/terrain_analytic.c
  src/trim.c
  src/terrain.c
  src/terrain_file.c
  src/feature_db.c
  src/feature_file.c
  src/text_file.c
  src/media.c
  src/visual.c
  src/pilot.c)
target_include_directories(lcac_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(lcac_core PUBLIC SUNDIALS::cvode SUNDIALS::kinsol SUNDIALS::nvecserial
  SUNDIALS::sunlinsoldense SUNDIALS::sunmatrixdense m)

add_library(lcac_config STATIC
  config/yaml_doc.c
  config/config_craft.c
  config/config_types.c
  config/config_scenario.c
  config/scenario.c)
target_link_libraries(lcac_config PUBLIC lcac_core PkgConfig::YAML)

# lcac-terrain: the terrain database generator (GDAL for DEMs and pictures).
add_library(lcac_terrain_gen STATIC
  terrain_gen/dem.c
  terrain_gen/procedural.c
  terrain_gen/typemap.c
  terrain_gen/picture.c
  terrain_gen/picture_colour.c
  terrain_gen/picture_map.c
  terrain_gen/map_frame.c
  terrain_gen/map_data.c
  terrain_gen/map_gnuplot.c
  terrain_gen/gnuplot_run.c
  terrain_gen/tg_error.c)
target_include_directories(lcac_terrain_gen PUBLIC terrain_gen)
target_compile_definitions(lcac_terrain_gen PRIVATE _POSIX_C_SOURCE=200809L)
target_link_libraries(lcac_terrain_gen PUBLIC lcac_config GDAL::GDAL)
add_executable(lcac-terrain terrain_gen/lcac_terrain_main.c)
target_compile_definitions(lcac-terrain PRIVATE _POSIX_C_SOURCE=200809L)
target_link_libraries(lcac-terrain PRIVATE lcac_terrain_gen lcac_version lcac_cli)
install(TARGETS lcac-terrain)


# The terrain databases of the built-in scenarios, made at build time by
# lcac-terrain: the procedural beach, and the demo valley from the GeoTIFF
# DEM this project made (deploy/terrain/dem/), each with its picture.
set(LCAC_TERRAIN_OUT ${CMAKE_CURRENT_BINARY_DIR}/terrain)
set(LCAC_TYPES ${LCAC_DEPLOY_DIR}/terrain/types.yaml)
add_custom_command(OUTPUT ${LCAC_TERRAIN_OUT}/beach.ltdb ${LCAC_TERRAIN_OUT}/beach.png
  COMMAND ${CMAKE_COMMAND} -E make_directory ${LCAC_TERRAIN_OUT}
  COMMAND lcac-terrain --quiet --out ${LCAC_TERRAIN_OUT}/beach.ltdb --types ${LCAC_TYPES}
          --procedural beach --features ${LCAC_DEPLOY_DIR}/terrain/beach.features
          --picture ${LCAC_TERRAIN_OUT}/beach.png
  DEPENDS lcac-terrain ${LCAC_TYPES} ${LCAC_DEPLOY_DIR}/terrain/beach.features
  COMMENT "Building the beach terrain database" VERBATIM)
set(LCAC_DEM ${LCAC_DEPLOY_DIR}/terrain/dem)
add_custom_command(OUTPUT ${LCAC_TERRAIN_OUT}/valley.ltdb ${LCAC_TERRAIN_OUT}/valley.png
  COMMAND ${CMAKE_COMMAND} -E make_directory ${LCAC_TERRAIN_OUT}
  COMMAND lcac-terrain --quiet --out ${LCAC_TERRAIN_OUT}/valley.ltdb --types ${LCAC_TYPES}
          --dem ${LCAC_DEM}/demo_valley.tif --dem-units m --typemap ${LCAC_DEM}/demo_valley.bands
          --picture ${LCAC_TERRAIN_OUT}/valley.png
  DEPENDS lcac-terrain ${LCAC_TYPES} ${LCAC_DEM}/demo_valley.tif ${LCAC_DEM}/demo_valley.bands
  COMMENT "Building the valley terrain database from the demo GeoTIFF" VERBATIM)
add_custom_target(lcac_terrain_dbs DEPENDS ${LCAC_TERRAIN_OUT}/beach.ltdb
  ${LCAC_TERRAIN_OUT}/valley.ltdb)

# The built-in craft, terrain types and scenarios: the files under deploy/,
# compiled into the programs so that they run with no file at hand.
file(GLOB LCAC_BUILTIN_SCENARIOS CONFIGURE_DEPENDS ${LCAC_DEPLOY_DIR}/scenarios/*.yaml)
set(LCAC_BUILTIN_FILES ${LCAC_DEPLOY_DIR}/craft/lcac.yaml ${LCAC_DEPLOY_DIR}/terrain/types.yaml
  ${LCAC_BUILTIN_SCENARIOS} ${LCAC_TERRAIN_OUT}/beach.ltdb ${LCAC_TERRAIN_OUT}/valley.ltdb
  ${LCAC_DEPLOY_DIR}/terrain/beach.features)
string(REPLACE ";" "|" LCAC_BUILTIN_FILES_ARG "${LCAC_BUILTIN_FILES}")
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/builtin_files.c
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/builtin_files.c
          -DFILES=${LCAC_BUILTIN_FILES_ARG} -P ${CMAKE_CURRENT_SOURCE_DIR}/world/embed_files.cmake
  DEPENDS ${LCAC_BUILTIN_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/world/embed_files.cmake
  COMMENT "Embedding the built-in craft, terrain types and scenarios" VERBATIM)

# lcac_world: the craft, the types, a scenario and its ground, and the run's
# files checked before it starts: what lcac-sim and every federate load.
add_library(lcac_world STATIC
  world/world.c
  world/initial.c
  world/builtin.c
  world/load.c
  world/ground.c
  world/run_files.c
  ${CMAKE_CURRENT_BINARY_DIR}/builtin_files.c)
target_include_directories(lcac_world PUBLIC world)
target_compile_definitions(lcac_world PRIVATE _POSIX_C_SOURCE=200809L)
target_link_libraries(lcac_world PUBLIC lcac_config)

add_library(lcac_simlib STATIC
  sim/sim.c
  sim/csv.c)
target_include_directories(lcac_simlib PUBLIC sim)
target_compile_definitions(lcac_simlib PRIVATE _POSIX_C_SOURCE=200809L)
target_link_libraries(lcac_simlib PUBLIC lcac_world)

add_executable(lcac-sim sim/lcac_sim_main.c)
target_compile_definitions(lcac-sim PRIVATE _POSIX_C_SOURCE=200809L)
target_link_libraries(lcac-sim PRIVATE lcac_simlib lcac_version lcac_cli)
install(TARGETS lcac-sim)
