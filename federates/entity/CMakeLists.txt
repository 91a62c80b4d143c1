# federates/entity/: the entity view (lcac-entity), included from
# federates/CMakeLists.txt.  lcac_entity_state is its DDS-free part, a
# craft state as an EntityState on WGS84 (entity_state.c), on the DIS
# gateway's geodesy and identity (lcac_dis_codec; dis_entity.c and
# dis_options.c of lcac_fed_dis); tests/dis/ tests it.  The federate is
# entity.c, its identity options entity_options.c.
add_library(lcac_entity_state STATIC entity/entity_state.c)
target_include_directories(lcac_entity_state PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/entity)
target_compile_definitions(lcac_entity_state PRIVATE _POSIX_C_SOURCE=200809L)
target_link_libraries(lcac_entity_state PUBLIC lcac_fed_dis)

lcac_federate(entity entity/entity_options.c)
target_link_libraries(lcac_fed_entity PUBLIC lcac_entity_state)
