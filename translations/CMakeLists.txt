# German and Simplified Chinese translations of the GUI: the .ts files are compiled by lrelease at
# build time and embedded into wsistack_ui as :/i18n/wsistack_<lang>.qm (ui/main/Language.cpp
# loads them). lupdate never runs during the build; refresh the .ts files by hand, see README.md
# (or build the manual target wsistack_ui_lupdate, which runs lupdate with the same options).
set(WSI_TS_FILES ${CMAKE_CURRENT_SOURCE_DIR}/wsistack_de.ts ${CMAKE_CURRENT_SOURCE_DIR}/wsistack_zh_CN.ts)
qt_add_translations(wsistack_ui
  TS_FILES ${WSI_TS_FILES}
  RESOURCE_PREFIX /i18n
  LUPDATE_OPTIONS -locations relative -no-obsolete
  LRELEASE_OPTIONS -silent)
