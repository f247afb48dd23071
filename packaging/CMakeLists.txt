# Debian package of the programs: `cpack -G DEB` in the build directory.
set(CPACK_PACKAGE_NAME "strippilot")
set(CPACK_PACKAGE_VENDOR "StripPilot")
set(CPACK_PACKAGE_CONTACT "StripPilot developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION "${PROJECT_VERSION}")
set(CPACK_GENERATOR "DEB")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Not found by shlibdeps: a CJK font for the zh_TW interface (else Chinese shows as empty boxes)
# and Qt's own zh_TW strings for the standard dialogs. CPack adds the shared-library dependencies.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "fonts-noto-cjk, qt6-translations-l10n")
set(CPACK_DEBIAN_PACKAGE_SECTION "science")
include(CPack)
