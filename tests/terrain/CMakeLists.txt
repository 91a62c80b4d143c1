# Tests of the terrain issue: the database, the feature index, the media and
# visual models, the generator.  Label: terrain.
lcac_add_test(test_terrain_db terrain test_terrain_db.c)
lcac_add_test(test_feature_db terrain test_feature_db.c)
lcac_add_test(test_media terrain test_media.c)
lcac_add_test(test_visual terrain test_visual.c)
target_link_libraries(test_visual PRIVATE lcac_terrain_gen)
lcac_add_test(test_terrain_gen terrain test_terrain_gen.c)
target_link_libraries(test_terrain_gen PRIVATE lcac_terrain_gen)
# PROJ (through the DIS codec, which links it): the oracle of a DEM's
# geodetic point
target_link_libraries(test_terrain_gen PRIVATE lcac_dis_codec)
# A terrain map's window and layout: long, thin tracks, points, a large
# database (core/terrain_gen/map_frame.h).
lcac_add_test(test_map_frame terrain test_map_frame.c)
target_link_libraries(test_map_frame PRIVATE lcac_terrain_gen)
# lcac-terrain --picture: the raster as before and the gnuplot map beside
# it, with its legend, height scale, scale bar and north arrow.
add_test(NAME terrain_picture_map
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_picture_map.sh $<TARGET_FILE:lcac-terrain>
          ${LCAC_DEPLOY_DIR})
set_tests_properties(terrain_picture_map PROPERTIES LABELS terrain TIMEOUT 120)
