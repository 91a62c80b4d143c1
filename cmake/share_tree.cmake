# share_tree.cmake - lays out the data the programs read, as it is
# installed under PREFIX/share/lcac, in the build tree's share/lcac, so that
# a program finds it from its own location (core/include/lcac/data_dir.h)
# in the build tree exactly as in an installed one.  Run by the lcac_share
# target on every build; file(COPY) skips the files that did not change.
#   cmake -DSOURCE_DIR=... -DBINARY_DIR=... -P share_tree.cmake
set(share ${BINARY_DIR}/share/lcac)
file(COPY ${SOURCE_DIR}/idl/lcac.idl DESTINATION ${share}/idl)
file(COPY ${SOURCE_DIR}/qos/lcac_qos.xml DESTINATION ${share}/qos)
foreach(dir craft cyclonedds manifests scenarios security systemd terrain)
  file(COPY ${SOURCE_DIR}/deploy/${dir} DESTINATION ${share})
endforeach()
# the terrain databases and pictures of the built-in scenarios, made by
# lcac-terrain at build time (core/CMakeLists.txt)
file(GLOB made ${BINARY_DIR}/core/terrain/*.ltdb ${BINARY_DIR}/core/terrain/*.png)
file(COPY ${made} DESTINATION ${share}/terrain)
