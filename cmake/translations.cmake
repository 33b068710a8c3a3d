# The window's translations: translations/gyrosphere_LANG.ts, compiled by Qt's lrelease (Debian
# qt6-l10n-tools) into .qm files that are built into the program under :/i18n. The target
# update_translations runs lupdate over the sources to add new texts to every .ts file.
find_program(GYRO_LRELEASE lrelease HINTS /usr/lib/qt6/bin "${QT6_INSTALL_PREFIX}/${QT6_INSTALL_LIBEXECS}" REQUIRED)
find_program(GYRO_LUPDATE lupdate HINTS /usr/lib/qt6/bin "${QT6_INSTALL_PREFIX}/${QT6_INSTALL_LIBEXECS}" REQUIRED)
file(GLOB GYRO_TS_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/translations/*.ts)
set(GYRO_QM_FILES)
foreach(ts IN LISTS GYRO_TS_FILES)
  get_filename_component(base ${ts} NAME_WE)
  set(qm ${CMAKE_BINARY_DIR}/i18n/${base}.qm)
  add_custom_command(OUTPUT ${qm} COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_BINARY_DIR}/i18n
    COMMAND ${GYRO_LRELEASE} -silent ${ts} -qm ${qm} DEPENDS ${ts} VERBATIM)
  list(APPEND GYRO_QM_FILES ${qm})
endforeach()
set_source_files_properties(${GYRO_QM_FILES} PROPERTIES GENERATED TRUE)
qt_add_resources(gyrosphere_ui "translations" PREFIX "/i18n" BASE ${CMAKE_BINARY_DIR}/i18n FILES ${GYRO_QM_FILES})

# lupdate's command, shared with the translation test (tests/translation_check.py), which checks
# that every text in the sources is in each .ts file and translated there.
set(GYRO_LUPDATE_ARGS -locations relative -tr-function-alias QT_TRANSLATE_NOOP+=GYRO_TRANSLATE_NOOP
    ${CMAKE_SOURCE_DIR}/app ${CMAKE_SOURCE_DIR}/core ${CMAKE_SOURCE_DIR}/ui)
add_custom_target(update_translations COMMAND ${GYRO_LUPDATE} -no-obsolete ${GYRO_LUPDATE_ARGS} -ts ${GYRO_TS_FILES}
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} VERBATIM)
