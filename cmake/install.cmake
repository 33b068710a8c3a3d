# Installs gyrosphere like a desktop application and packs it for Debian:
#   cmake --install build --prefix PREFIX     (or: cd build && cpack -G DEB)
include(GNUInstallDirs)

set(GYRO_APP_ID org.gyrosphere.gyrosphere)
# Where the repository is published: the AppStream screenshot and homepage point there.
set(GYRO_PROJECT_URL "https://gyrosphere.org" CACHE STRING "The project's public address, for the AppStream metadata")

install(TARGETS gyrosphere RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The private libraries (see CMakeLists.txt) in lib/gyrosphere: the program finds them, and the
# window's library, relative to itself.
install(TARGETS gyrosphere_core gyrosphere_files LIBRARY DESTINATION ${GYRO_INSTALL_PRIVATE_LIBDIR} NAMELINK_SKIP)
install(TARGETS gyrosphere_window LIBRARY DESTINATION ${GYRO_INSTALL_PRIVATE_LIBDIR})
set_target_properties(gyrosphere PROPERTIES INSTALL_RPATH "$ORIGIN/${GYRO_INSTALL_BIN_TO_LIB}")
set_target_properties(gyrosphere_core gyrosphere_files gyrosphere_window PROPERTIES INSTALL_RPATH "$ORIGIN")
# The presets as data: an installed program reads them from PREFIX/share/gyrosphere/presets.
install(FILES ${GYRO_PRESET_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/gyrosphere/presets)
install(FILES resources/desktop/${GYRO_APP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
configure_file(resources/desktop/${GYRO_APP_ID}.metainfo.xml.in ${CMAKE_BINARY_DIR}/${GYRO_APP_ID}.metainfo.xml @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/${GYRO_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)

# Icons: the scalable one, and PNGs rendered from it at build time so that they always match.
install(FILES resources/icons/gyrosphere.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps
        RENAME ${GYRO_APP_ID}.svg)
add_executable(gyrosphere_rendericon resources/rendericon.cpp)
target_link_libraries(gyrosphere_rendericon PRIVATE Qt6::Gui Qt6::Svg)
set(GYRO_ICON_PNGS)
foreach(size 64 256)
  set(png ${CMAKE_BINARY_DIR}/icons/${size}/${GYRO_APP_ID}.png)
  add_custom_command(OUTPUT ${png}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/icons/${size}
    COMMAND gyrosphere_rendericon ${CMAKE_SOURCE_DIR}/resources/icons/gyrosphere.svg ${size} ${png}
    DEPENDS gyrosphere_rendericon ${CMAKE_SOURCE_DIR}/resources/icons/gyrosphere.svg VERBATIM)
  list(APPEND GYRO_ICON_PNGS ${png})
  install(FILES ${png} DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
endforeach()

# The man page says what --help says: it is made from it.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(GYRO_MANPAGE ${CMAKE_BINARY_DIR}/gyrosphere.1)
add_custom_command(OUTPUT ${GYRO_MANPAGE}
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/manpage.py $<TARGET_FILE:gyrosphere> ${GYRO_MANPAGE} ${PROJECT_VERSION}
  DEPENDS gyrosphere ${CMAKE_SOURCE_DIR}/scripts/manpage.py VERBATIM)
install(FILES ${GYRO_MANPAGE} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
add_custom_target(gyrosphere_install_files ALL DEPENDS ${GYRO_ICON_PNGS} ${GYRO_MANPAGE})

# The Debian package; its dependencies are computed from the binary (dpkg-shlibdeps).
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME gyrosphere)
set(CPACK_PACKAGE_VENDOR "The gyrosphere developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "simulator of a spherical rolling robot driven by a gyro inside its shell")
set(CPACK_PACKAGE_DESCRIPTION "gyrosphere simulates, in real time, a spherical robot driven by a momentum wheel
inside its shell: the three-body model with stick/slip rolling contact and friction, a 3D view,
live plots and sliders for every parameter, exact session replay, export and sweeps.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# dpkg-shlibdeps reads the program and every library, the window's too; gyrosphere's own
# libraries, which no other package provides, are found where they were built.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS_PRIVATE_DIRS ${CMAKE_LIBRARY_OUTPUT_DIRECTORY})
# The Python module (python/) is built for one Python version and needs NumPy; the program does
# not, so they are suggested, not required.
if(TARGET gyrosphere_python)
  set(CPACK_DEBIAN_PACKAGE_SUGGESTS "python3 (>= ${PYTHON_VERSION_MAJOR}.${PYTHON_VERSION_MINOR}), python3 (<< ${PYTHON_VERSION_MAJOR}.${PYTHON_NEXT_MINOR}), python3-numpy, python3-pandas")
endif()
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "The gyrosphere developers <gyrosphere@gyrosphere.org>")
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE ${GYRO_PROJECT_URL})
set(CPACK_RESOURCE_FILE_LICENSE ${CMAKE_SOURCE_DIR}/LICENSE)
include(CPack)
