# `cpack` (or `cmake --build build --target package`) builds rotkit_VERSION_ARCH.deb from the
# install rules. rotkit links only libc, libstdc++, libgcc and libfmt (Eigen, CLI11 and
# nlohmann-json are header-only); dpkg-shlibdeps, when installed (dpkg-dev), computes the exact
# Depends, else the list below is used.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME rotkit)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "3D rotations from the command line")
set(CPACK_PACKAGE_DESCRIPTION
    "Convert, compose, interpolate and integrate 3D rotations in any representation, on \
arguments or on CSV/TSV/JSON streams, explicit about every convention.")
set(CPACK_PACKAGE_CONTACT "rotkit maintainers <rotkit@localhost>")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
find_program(ROTKIT_DPKG_SHLIBDEPS dpkg-shlibdeps)
if(ROTKIT_DPKG_SHLIBDEPS)
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
else()
  set(CPACK_DEBIAN_PACKAGE_DEPENDS "libc6 (>= 2.34), libstdc++6 (>= 12), libgcc-s1 (>= 3.0), libfmt9 (>= 9.1.0)")
endif()
include(CPack)
