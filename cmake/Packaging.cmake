# Installation of the documentation and examples, and the Debian package (cpack -G DEB, checked by
# .ci/package). The programs install themselves (app/*/CMakeLists.txt), the desktop file, icons and
# AppStream metadata are resources/CMakeLists.txt's. Paths follow GNUInstallDirs.
set(HARLEY_DOC_DIR ${CMAKE_INSTALL_DATADIR}/doc/harley-studio)
install(FILES README.md docs/user-guide.md docs/formats.md docs/performance.md
              resources/licences/THIRD-PARTY.md
        DESTINATION ${HARLEY_DOC_DIR})
install(DIRECTORY docs/images DESTINATION ${HARLEY_DOC_DIR})
# The bundled cases (make-examples.py rebuilds two of them from the test data, which is not installed).
install(DIRECTORY examples/ DESTINATION ${HARLEY_DOC_DIR}/examples PATTERN make-examples.py EXCLUDE
        PATTERN .gitignore EXCLUDE)

set(CPACK_PACKAGE_NAME harley-studio)
set(CPACK_PACKAGE_VENDOR "HARLEY Studio")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "2-D triangulator and mesh generator for CFD, after NASA's HARLEY")
set(CPACK_PACKAGE_CONTACT "HARLEY Studio developers")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # harley-studio_<version>_amd64.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION
    "2-D triangulator and mesh generator for CFD, after NASA's HARLEY
 Incremental point insertion with local edge swapping, MaxMin (Delaunay) and MinMax
 triangulations with exact predicates; refinement, smoothing, adaptation to a flow
 solution and partitioning. harley-studio is the desktop application (Qt 6 and VTK),
 harley the command-line program with the manual's flags and files, harley-field a
 writer of exact Euler fields for the examples.")
# The run-time libraries are found by dpkg-shlibdeps (package dpkg-dev); Qt's platform plugins (the xcb
# window system) are loaded at run time, so no library names them.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "qt6-qpa-plugins")
include(CPack)
