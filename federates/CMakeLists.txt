# federates/: the DDS federates, thin adaptors around core/, and the small
# federate runtime they share (participant, partition, QoS from qos/,
# status and liveliness, logical time, signals).
find_package(LibXml2 REQUIRED)

# lcac_fed_base: the role table and the clocks, without DDS, for the
# runtime and for the launchers (lcac-deploy checks manifests with the
# roles and times its children with the clock)
add_library(lcac_fed_base STATIC runtime/fed_roles.c runtime/fed_clock.c)
target_include_directories(lcac_fed_base PUBLIC runtime)
target_compile_definitions(lcac_fed_base PRIVATE _POSIX_C_SOURCE=200809L)
# lcac_cli: the log line, the usage error and the exit codes, for every
# program built on the runtime or the launchers
target_link_libraries(lcac_fed_base PUBLIC lcac_cli)

add_library(lcac_fedrt STATIC
  runtime/qos.c
  runtime/qos_xml.c
  runtime/qos_policies.c
  runtime/fom.c
  runtime/fom_topics.c
  runtime/fed.c
  runtime/fed_options.c
  runtime/fed_peers.c
  runtime/fed_control.c
  runtime/fed_release.c
  runtime/fed_admit.c
  runtime/fed_ddslog.c
  runtime/fed_hold.c
  runtime/fed_input.c
  runtime/fed_batch.c
  runtime/fed_frames.c
  runtime/fed_args.c
  runtime/fed_fom.c
  runtime/fom_ranges.c
  runtime/fom_checks.c
  runtime/fed_run.c
  runtime/fed_snapshots.c
  runtime/fed_rt.c
  runtime/fed_standby.c
  runtime/fed_rejoin.c
  runtime/fed_world.c)
target_include_directories(lcac_fedrt PUBLIC runtime)
target_compile_definitions(lcac_fedrt PRIVATE _POSIX_C_SOURCE=200809L)
# lcac_world: what a run loads (the craft, the types, the scenario and its
# ground) and the schedule's constants, which every federate takes as
# lcac-sim does; the federates never link lcac-sim's executive (lcac_simlib)
# but the recorder, which writes lcac-sim's CSV.
target_link_libraries(lcac_fedrt PUBLIC lcac_fed_base lcac_idl lcac_world CycloneDDS::ddsc
  LibXml2::LibXml2 Threads::Threads)
# lcac_version: --version, one of the common options (fed_options.c), so
# every program built on the runtime answers it.
target_link_libraries(lcac_fedrt PRIVATE lcac_version)
# lcac_data_dir: the QoS profiles' default place, share/lcac/qos/ beside
# the program (qos.c)
target_link_libraries(lcac_fedrt PRIVATE lcac_data_dir)

# The object model's text, compiled in so every federate hashes the same IDL.
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/fom_text.c
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/fom_text.c
          -DIN=${PROJECT_SOURCE_DIR}/idl/lcac.idl -P ${CMAKE_CURRENT_SOURCE_DIR}/runtime/embed_fom.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/idl/lcac.idl ${CMAKE_CURRENT_SOURCE_DIR}/runtime/embed_fom.cmake
  COMMENT "Embedding the federation object model" VERBATIM)
target_sources(lcac_fedrt PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/fom_text.c)

# One library and one thin program per federate (federates/README.md).
# lcac_federate(ROLE) builds lcac_fed_ROLE from ROLE/ROLE.c and lcac-ROLE
# from ROLE/main.c; a role's own CMakeLists.txt calls it.
function(lcac_federate role)
  add_library(lcac_fed_${role} STATIC ${role}/${role}.c ${ARGN})
  target_include_directories(lcac_fed_${role} PUBLIC ${role})
  target_compile_definitions(lcac_fed_${role} PRIVATE _POSIX_C_SOURCE=200809L)
  target_link_libraries(lcac_fed_${role} PUBLIC lcac_fedrt)
  add_executable(lcac-${role} ${role}/main.c)
  target_compile_definitions(lcac-${role} PRIVATE _POSIX_C_SOURCE=200809L)
  target_link_libraries(lcac-${role} PRIVATE lcac_fed_${role})
  install(TARGETS lcac-${role})
endfunction()

foreach(role IN ITEMS scenario weight visual media propulsion overland motion recorder replay)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${role}/CMakeLists.txt)
    include(${role}/CMakeLists.txt)
  endif()
endforeach()
include(launch/CMakeLists.txt)
add_subdirectory(dis)
# the entity view: the DIS gateway's geodesy and identity as a DDS topic
include(entity/CMakeLists.txt)
