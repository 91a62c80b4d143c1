# tests/deploy/interop: another vendor's DDS reads and writes the federation's
# topics.  lcac-fastdds-pilot is built with eProsima Fast DDS 2.9
# (Debian: libfastrtps-dev, libfastcdr-dev, fastddsgen) from idl/lcac.idl
# alone: Fast DDS-Gen runs on the IDL at build time and its output stays in
# the build tree.  No Cyclone DDS and no project library is linked in.
option(LCAC_INTEROP "Build the Fast DDS interoperability test (needs libfastrtps-dev, fastddsgen)" ON)
if(NOT LCAC_INTEROP)
  return()
endif()

find_program(LCAC_FASTDDSGEN fastddsgen)
find_package(fastcdr QUIET)
find_package(fastrtps QUIET)
if(NOT LCAC_FASTDDSGEN OR NOT fastcdr_FOUND OR NOT fastrtps_FOUND)
  message(FATAL_ERROR "tests/deploy/interop needs Fast DDS: run deploy/install-deps.sh "
    "(libfastrtps-dev libfastcdr-dev fastddsgen), or configure with -DLCAC_INTEROP=OFF")
endif()
enable_language(CXX)

set(gen ${CMAKE_CURRENT_BINARY_DIR}/fastddsgen)
set(gen_files ${gen}/lcac.h ${gen}/lcac.cxx ${gen}/lcacPubSubTypes.h ${gen}/lcacPubSubTypes.cxx)
add_custom_command(OUTPUT ${gen_files}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${gen}
  COMMAND ${LCAC_FASTDDSGEN} -replace -d ${gen} -t ${gen} ${PROJECT_SOURCE_DIR}/idl/lcac.idl
  DEPENDS ${PROJECT_SOURCE_DIR}/idl/lcac.idl
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  COMMENT "Fast DDS-Gen: the Fast DDS types of idl/lcac.idl" VERBATIM)

# The generated code is not ours: compiled without our warnings (-w), in a
# library of its own so our sources keep -Wall -Wextra (-Werror).  It is
# compiled as generated, unchanged.
add_library(lcac_fastdds_types STATIC ${gen}/lcac.cxx ${gen}/lcacPubSubTypes.cxx)
target_include_directories(lcac_fastdds_types PUBLIC ${gen})
target_compile_options(lcac_fastdds_types PRIVATE -w)
target_compile_features(lcac_fastdds_types PUBLIC cxx_std_14)
target_link_libraries(lcac_fastdds_types PUBLIC fastrtps fastcdr)

# The object model's text, for FederateStatus.fom_hash (idl/README.md).
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/fom_text.c
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/fom_text.c
          -DIN=${PROJECT_SOURCE_DIR}/idl/lcac.idl -P ${PROJECT_SOURCE_DIR}/federates/runtime/embed_fom.cmake
  DEPENDS ${PROJECT_SOURCE_DIR}/idl/lcac.idl ${PROJECT_SOURCE_DIR}/federates/runtime/embed_fom.cmake
  COMMENT "Embedding the federation object model (Fast DDS pilot)" VERBATIM)

add_executable(lcac-fastdds-pilot fastdds_pilot.cpp asan_options.cpp pilot_options.cpp federation_link.cpp fastdds_qos.cpp
  fom_hash.cpp ${CMAKE_CURRENT_BINARY_DIR}/fom_text.c)
target_link_libraries(lcac-fastdds-pilot PRIVATE lcac_fastdds_types)


# A generic reader of the entity view (deploy_interop_entity): Fast DDS's
# default DataReader QoS but reliable and transient local, nothing else.
add_executable(lcac-fastdds-entity-reader fastdds_entity_reader.cpp asan_options.cpp fastdds_qos.cpp)
target_link_libraries(lcac-fastdds-entity-reader PRIVATE lcac_fastdds_types)

# The Cyclone end of the pair test (deploy_interop_pair): a stand-in for
# motion on the project's runtime and QoS file, which checks every
# PilotControls the Fast DDS pilot writes, on the wire and decoded.
add_executable(interop_standin cyclone_standin.c)
target_link_libraries(interop_standin PRIVATE lcac_fedrt)
target_compile_definitions(interop_standin PRIVATE _POSIX_C_SOURCE=200809L
  LCAC_QOS_FILE_PATH="${PROJECT_SOURCE_DIR}/qos/lcac_qos.xml")
