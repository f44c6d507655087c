# The Debian package (scripts/package.sh; docs/packaging.md): the workbench, the CLI, the core
# libraries and plugins (lib/agrimap, $ORIGIN RUNPATHs), the translations, the demo, the
# desktop entry with its icons and MIME type, man pages and bash completion.
set(pkg_src ${PROJECT_SOURCE_DIR}/packaging)
set(pkg_out ${PROJECT_BINARY_DIR}/packaging)
file(MAKE_DIRECTORY ${pkg_out})

# Desktop integration: a double-click on *.agrimap.json opens the workbench.
install(FILES ${pkg_src}/agrimap.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${pkg_src}/agrimap-mime.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
        RENAME agrimap.xml)
install(FILES ${pkg_src}/agrimap.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
install(FILES ${pkg_src}/agrimap-cli.bash-completion
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME agrimap-cli)
install(FILES ${pkg_src}/copyright DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/agrimap)

# Generated files: PNG icons (rsvg-convert), man pages (pandoc, from docs/cli.md and
# docs/agrimap.1.md), the changelog; each gzip -n, so the bytes do not depend on the time.
find_program(AGRIMAP_RSVG_CONVERT rsvg-convert)
find_program(AGRIMAP_PANDOC pandoc)
find_program(AGRIMAP_GZIP gzip)
set(pkg_generated)
if(AGRIMAP_RSVG_CONVERT)
  foreach(size 48 64 128 256)
    set(png ${pkg_out}/icons/${size}x${size}/apps/agrimap.png)
    add_custom_command(OUTPUT ${png}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${pkg_out}/icons/${size}x${size}/apps
      COMMAND ${AGRIMAP_RSVG_CONVERT} -w ${size} -h ${size} ${pkg_src}/agrimap.svg -o ${png}
      DEPENDS ${pkg_src}/agrimap.svg VERBATIM)
    list(APPEND pkg_generated ${png})
  endforeach()
  install(DIRECTORY ${pkg_out}/icons/ DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor
          FILES_MATCHING PATTERN "*.png")
else()
  message(STATUS "rsvg-convert not found: the package gets only the SVG icon")
endif()

function(agrimap_man_page page)  # page: agrimap or agrimap-cli; ARGN: the Markdown sources
  set(gz ${pkg_out}/man/${page}.1.gz)
  add_custom_command(OUTPUT ${gz}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${pkg_out}/man
    COMMAND sh -c "'${AGRIMAP_PANDOC}' --standalone --from markdown --to man \
--metadata title=${page} --metadata section=1 --metadata date= \
--metadata 'header=agrimap manual' --metadata 'footer=agrimap ${PROJECT_VERSION}' \
\"$@\" | '${AGRIMAP_GZIP}' -9n > '${gz}'" sh ${ARGN}
    DEPENDS ${ARGN} VERBATIM)
  set(pkg_generated ${pkg_generated} ${gz} PARENT_SCOPE)
  install(FILES ${gz} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endfunction()
if(AGRIMAP_PANDOC AND AGRIMAP_GZIP)
  agrimap_man_page(agrimap ${PROJECT_SOURCE_DIR}/docs/agrimap.1.md)
  agrimap_man_page(agrimap-cli ${pkg_src}/agrimap-cli.1.md ${PROJECT_SOURCE_DIR}/docs/cli.md)
else()
  message(STATUS "pandoc not found: no man pages (scripts/install-deps.sh installs it)")
endif()
if(AGRIMAP_GZIP)
  set(changelog ${pkg_out}/changelog.gz)
  add_custom_command(OUTPUT ${changelog}
    COMMAND sh -c "'${AGRIMAP_GZIP}' -9n < '${pkg_src}/changelog' > '${changelog}'"
    DEPENDS ${pkg_src}/changelog VERBATIM)
  list(APPEND pkg_generated ${changelog})
  install(FILES ${changelog} DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/agrimap)
endif()
add_custom_target(agrimap_package_files ALL DEPENDS ${pkg_generated})

# cpack (and the install target) install what is built and build nothing: the package test
# packs the tree ctest runs in; scripts/package.sh builds first.
set(CMAKE_SKIP_INSTALL_ALL_DEPENDENCY ON)
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME agrimap)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "agrimap developers <agrimap@users.noreply.github.com>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "mapping workbench for agricultural robots")
set(CPACK_PACKAGE_DESCRIPTION
    "agrimap turns recorded sensor data of agricultural robots (ROS 1/2 bags,\n"
    "LAS, laser logs) into maps and paths: a Qt6/VTK workbench that runs mapping\n"
    "pipelines step by step with live parameter tuning, and agrimap-cli, the same\n"
    "pipelines headless. Greenhouse, orchard, vineyard, maize-field and UAV\n"
    "lane-mapping methods come as plugins. A simulated demo project is in\n"
    "/usr/share/agrimap/demo.")
string(REPLACE ";" "" CPACK_PACKAGE_DESCRIPTION "${CPACK_PACKAGE_DESCRIPTION}")
set(CPACK_PACKAGE_HOMEPAGE_URL "https://github.com/agrimap/agrimap")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS
    ${CPACK_PACKAGING_INSTALL_PREFIX}/${AGRIMAP_LIB_INSTALL_DIR})
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)
set(CPACK_DEBIAN_COMPRESSION_TYPE gzip)  # xz takes minutes on 2 cores for the demo bag
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # agrimap_<version>_amd64.deb
set(CPACK_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS
    OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
include(CPack)

# The package installed into a scratch root and run from there (docs/packaging.md).
if(AGRIMAP_BUILD_TESTS)
  add_test(NAME package COMMAND bash ${PROJECT_SOURCE_DIR}/tests/package/package_test.sh
           ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties(package PROPERTIES LABELS package TIMEOUT 900 SKIP_RETURN_CODE 77
                       RUN_SERIAL ON)
endif()
