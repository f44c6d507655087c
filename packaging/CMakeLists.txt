# Debian package of the workbench, the CLI, the core libraries and the plugins:
#   cmake --build build --target package
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME agrimap)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "agrimap developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Mapping workbench for agricultural robots")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
include(CPack)
