# The desktop app's translations. English is the source language; strippilot_zh_TW.ts holds
# Traditional Chinese (Taiwan) and strippilot_en.ts only the English plural forms ("%n error(s)"
# read "1 error", "2 errors"). lrelease runs in every build and the .qm files are embedded under
# :/i18n (where app/desktop/language.cpp looks first) and installed to share/strippilot/translations.
# lupdate never runs by itself: `cmake --build <dir> --target update_translations` rescans the
# sources into the .ts files (docs/translating.md).
find_package(Qt6 6.4 REQUIRED COMPONENTS LinguistTools)

set(STRIPPILOT_ZH_TW_TS ${CMAKE_CURRENT_SOURCE_DIR}/strippilot_zh_TW.ts)
set(STRIPPILOT_EN_TS ${CMAKE_CURRENT_SOURCE_DIR}/strippilot_en.ts)

# Every source with user-visible text: the app, every widgets/ library and the core, whose error
# messages and path-check findings the app shows (core marks them with QCoreApplication::translate;
# new files are picked up at the next configure). The CLI installs no translator and stays English.
file(GLOB_RECURSE STRIPPILOT_TR_SOURCES CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/app/desktop/*.cpp ${PROJECT_SOURCE_DIR}/app/desktop/*.h
    ${PROJECT_SOURCE_DIR}/widgets/*.cpp ${PROJECT_SOURCE_DIR}/widgets/*.h
    ${PROJECT_SOURCE_DIR}/core/*.cpp)

# An object library, so that the resource's objects (and their static initialiser) are linked into
# each program that uses it: the app and tests/i18n carry the same :/i18n resource.
add_library(sp_translations OBJECT)
target_link_libraries(sp_translations PRIVATE Qt6::Core)

qt_add_lupdate(sp_translations
    TS_FILES ${STRIPPILOT_ZH_TW_TS}
    SOURCES ${STRIPPILOT_TR_SOURCES}
    INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR}/app/desktop ${PROJECT_SOURCE_DIR}/widgets ${PROJECT_SOURCE_DIR}/core
    OPTIONS -locations relative -no-obsolete)
# The English file holds the plural forms alone; update_translations refreshes it too.
add_custom_target(sp_translations_en_lupdate
    COMMAND Qt6::lupdate -pluralonly -source-language en -target-language en -locations relative -no-obsolete
        ${STRIPPILOT_TR_SOURCES} -ts ${STRIPPILOT_EN_TS}
    DEPENDS Qt6::lupdate
    VERBATIM)
add_dependencies(update_translations sp_translations_en_lupdate)

qt_add_lrelease(sp_translations
    TS_FILES ${STRIPPILOT_ZH_TW_TS} ${STRIPPILOT_EN_TS}
    QM_FILES_OUTPUT_VARIABLE STRIPPILOT_QM_FILES
    OPTIONS -silent)
qt_add_resources(sp_translations "strippilot_translations"
    PREFIX "/i18n"
    BASE "${CMAKE_CURRENT_BINARY_DIR}"
    FILES ${STRIPPILOT_QM_FILES})

target_link_libraries(strippilot PRIVATE sp_translations)
install(FILES ${STRIPPILOT_QM_FILES} DESTINATION share/strippilot/translations)
