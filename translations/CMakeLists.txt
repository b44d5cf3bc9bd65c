# German and Simplified Chinese translations of the GUI, and the English plural forms of the %n
# strings (wsistack_en.ts, made with lupdate -pluralonly): the .ts files are compiled by lrelease at
# build time and embedded into wsistack_ui as :/i18n/wsistack_<lang>.qm (ui/main/Language.cpp
# loads them). lupdate never runs during the build; refresh the .ts files by hand: translations/README.md.
# (The manual target wsistack_ui_lupdate runs lupdate without -pluralonly: it would fill
# wsistack_en.ts with every message, unfinished and harmless; prefer the README commands.)
set(WSI_TS_FILES ${CMAKE_CURRENT_SOURCE_DIR}/wsistack_de.ts ${CMAKE_CURRENT_SOURCE_DIR}/wsistack_zh_CN.ts
                 ${CMAKE_CURRENT_SOURCE_DIR}/wsistack_en.ts)
qt_add_translations(wsistack_ui
  TS_FILES ${WSI_TS_FILES}
  RESOURCE_PREFIX /i18n
  LUPDATE_OPTIONS -locations relative -no-obsolete
  LRELEASE_OPTIONS -silent)
