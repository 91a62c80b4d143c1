# install.cmake - what `cmake --install` lays out under the prefix, and the
# .deb CPack makes of it:
#   bin/                    every program (installed where each is built)
#   lib/liblcac_*.a         lcac::core and lcac::config, static
#   include/lcac/           their headers
#   lib/cmake/lcac/         find_package(lcac)
#   lib/pkgconfig/lcac.pc   pkg-config
#   share/lcac/             IDL, QoS profiles, Cyclone DDS configurations,
#                           craft, terrain types and databases, scenarios,
#                           manifests, DDS Security scripts, systemd units
#   share/man/man1/         a man page per program (man_pages.cmake)
#   share/doc/lcac/         README.md, LICENSE and docs/
# Nothing installed names the build machine's paths: the programs find
# share/lcac from their own location (core/include/lcac/data_dir.h), the
# CMake package and the pkg-config file from theirs.
include(CMakePackageConfigHelpers)

set(LCAC_INSTALL_DATA_DIR ${CMAKE_INSTALL_DATADIR}/lcac)
set(LCAC_INSTALL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/lcac)

# The data, laid out in the build tree first (share_tree.cmake) and
# installed from there, so the two layouts cannot differ.
add_custom_target(lcac_share ALL
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DBINARY_DIR=${PROJECT_BINARY_DIR}
          -P ${PROJECT_SOURCE_DIR}/cmake/share_tree.cmake
  COMMENT "Laying out share/lcac in the build tree" VERBATIM)
add_dependencies(lcac_share lcac_terrain_dbs)
install(DIRECTORY ${PROJECT_BINARY_DIR}/share/lcac/ DESTINATION ${LCAC_INSTALL_DATA_DIR}
  USE_SOURCE_PERMISSIONS PATTERN "lcac-federate@.service" EXCLUDE)
# The federate unit names the installed programs' folder, known only when
# installing (CPack installs under its own prefix).
install(CODE "
  set(LCAC_BINDIR \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}\")
  configure_file(\"${PROJECT_SOURCE_DIR}/deploy/systemd/lcac-federate@.service\"
    \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${LCAC_INSTALL_DATA_DIR}/systemd/lcac-federate@.service\"
    @ONLY)")
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${PROJECT_SOURCE_DIR}/LICENSE
  DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs DESTINATION ${CMAKE_INSTALL_DOCDIR})

# The libraries an integrator links, with their headers.
set_target_properties(lcac_core PROPERTIES EXPORT_NAME core)
set_target_properties(lcac_config PROPERTIES EXPORT_NAME config)
install(TARGETS lcac_core lcac_config EXPORT lcacTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/core/include/lcac DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT lcacTargets NAMESPACE lcac:: DESTINATION ${LCAC_INSTALL_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/lcacConfig.cmake.in
  ${PROJECT_BINARY_DIR}/lcacConfig.cmake INSTALL_DESTINATION ${LCAC_INSTALL_CMAKE_DIR}
  PATH_VARS LCAC_INSTALL_DATA_DIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/lcacConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/lcacConfig.cmake ${PROJECT_BINARY_DIR}/lcacConfigVersion.cmake
  DESTINATION ${LCAC_INSTALL_CMAKE_DIR})
configure_file(${PROJECT_SOURCE_DIR}/cmake/lcac.pc.in ${PROJECT_BINARY_DIR}/lcac.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/lcac.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

include(${PROJECT_SOURCE_DIR}/cmake/man_pages.cmake)

# CPack: `cpack -G DEB` in the build tree makes lcac_VERSION_ARCH.deb of
# the same tree under /usr; dpkg-shlibdeps works out the Debian packages
# the programs' shared libraries come from.
set(CPACK_PACKAGE_NAME lcac)
set(CPACK_PACKAGE_VENDOR "LCAC overland federation")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "Real-time LCAC hovercraft overland simulation as a Cyclone DDS federation")
set(CPACK_PACKAGE_CONTACT "LCAC overland federation developers <lcac@localhost>")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# the launcher's plots; and what building against lcac::core needs
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "gnuplot-nox | gnuplot")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "libsundials-dev, libyaml-dev, pkg-config, cyclonedds-tools")
include(CPack)
