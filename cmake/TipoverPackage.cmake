# The Debian package (CPack DEB): scripts/package configures with -DCMAKE_INSTALL_PREFIX=/usr
# and runs cpack. Runtime libraries come from dpkg-shlibdeps; what it cannot see is named.

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME tipover-studio)
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_PACKAGE_VENDOR "Tipover Studio")
set(TIPOVER_PACKAGE_MAINTAINER "Tipover Studio maintainers <maintainers@users.noreply.tipoverstudio.example>"
    CACHE STRING "The Debian package's Maintainer field")
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${TIPOVER_PACKAGE_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "tip-over stability of wheeled mobile manipulators, live")
set(CPACK_PACKAGE_DESCRIPTION
  "Tipover Studio computes how close a wheeled mobile manipulator is to tipping
over: from a URDF, a robot profile and the state of one instant, the tip-over
moment about every edge of the support polygon (improved tip-over moment
stability criterion), the ZMP, the force-angle margin, the moment-height
measure, the wheels' normal forces and traction, and the avoidance step that
keeps the robot upright.

This package holds the desktop application tipover-studio, the command-line
program tipover, the built-in paper robot and example sessions.")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_PACKAGING_INSTALL_PREFIX "${CMAKE_INSTALL_PREFIX}")
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Not linked, so not seen by dpkg-shlibdeps: a GL driver (Mesa; llvmpipe without a GPU) for
# the 3D view. The xcb and offscreen platform plugins come with libqt6gui6 (a shlibdep);
# qt6-wayland is the native Wayland plugin (without it Qt uses XWayland).
set(CPACK_DEBIAN_PACKAGE_DEPENDS "libgl1-mesa-dri")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qt6-wayland")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "xvfb")

# The Debian changelog (packaging/changelog, one entry per release), compressed as Debian's are.
find_program(TIPOVER_GZIP gzip REQUIRED)
add_custom_command(OUTPUT "${CMAKE_BINARY_DIR}/changelog.gz"
  COMMAND "${TIPOVER_GZIP}" -9nc "${PROJECT_SOURCE_DIR}/packaging/changelog" > "${CMAKE_BINARY_DIR}/changelog.gz"
  DEPENDS "${PROJECT_SOURCE_DIR}/packaging/changelog"
  COMMENT "Debian changelog")
add_custom_target(tipover-changelog ALL DEPENDS "${CMAKE_BINARY_DIR}/changelog.gz")
install(FILES "${CMAKE_BINARY_DIR}/changelog.gz" DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/tipover-studio)
include(CPack)
