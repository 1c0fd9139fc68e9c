# Translations of bimesh studio: the GUI's tr() strings and the stage texts the plugins mark with
# QT_TRANSLATE_NOOP(stage id or StageInfo::translationContext, ...), spelled out at every text:
# lupdate does not expand macros, so a wrapper macro would hide them (the check below fails on one).
# `cmake --build build --target bimesh_studio_lupdate` updates the .ts files from the sources;
# lrelease builds bin/translations/bimesh_<lang>.qm, which bimesh-studio loads for the language
# chosen in its settings or else the system locale (installed: share/bimesh/translations).
file(GLOB_RECURSE _tr_sources CONFIGURE_DEPENDS
  "${PROJECT_SOURCE_DIR}/app/studio/*.cpp" "${PROJECT_SOURCE_DIR}/app/studio/*.h"
  "${PROJECT_SOURCE_DIR}/plugins/*.cpp" "${PROJECT_SOURCE_DIR}/plugins/*.h")
set(_ts_files bimesh_de.ts)
set_source_files_properties(${_ts_files} PROPERTIES OUTPUT_LOCATION "${PROJECT_BINARY_DIR}/bin/translations")
# No source locations in the .ts: they would change with every edit of the sources.
qt_add_translations(bimesh_studio
  TS_FILES ${_ts_files}
  SOURCES ${_tr_sources}
  LUPDATE_OPTIONS -locations none
  QM_FILES_OUTPUT_VARIABLE _qm_files)
install(FILES ${_qm_files} DESTINATION "${CMAKE_INSTALL_DATADIR}/bimesh/translations" COMPONENT runtime)

if(BIMESH_BUILD_TESTS)
  find_program(BIMESH_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(BIMESH_SYSTEM_PYTHON)
    # Fails when a string of the sources is missing from a .ts file or left untranslated.
    foreach(ts IN LISTS _ts_files)
      add_test(NAME translations.${ts}
        COMMAND ${BIMESH_SYSTEM_PYTHON} "${CMAKE_CURRENT_SOURCE_DIR}/check_ts.py"
                --lupdate "$<TARGET_FILE:Qt6::lupdate>" --ts "${CMAKE_CURRENT_SOURCE_DIR}/${ts}"
                --work "${CMAKE_CURRENT_BINARY_DIR}/check"
                "${PROJECT_SOURCE_DIR}/app/studio" "${PROJECT_SOURCE_DIR}/plugins")
      set_tests_properties(translations.${ts} PROPERTIES LABELS translations TIMEOUT 120)
    endforeach()
  endif()
endif()
