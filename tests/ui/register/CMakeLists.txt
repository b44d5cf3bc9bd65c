# (Paths use CMAKE_CURRENT_LIST_DIR / CMAKE_BINARY_DIR so that the file also works when include()d.)
# Qt tests of the register and results widgets (ui/register, ui/results), one executable per
# *Test.cpp, offscreen, same pattern as tests/ui/CMakeLists.txt (included from there with
# add_subdirectory(register)). Screenshots go to the build's tests/ui/screenshots/ folder.
file(GLOB WSI_UI_REGISTER_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_LIST_DIR}/*Test.cpp)
get_filename_component(WSI_UI_REGISTER_SCREENSHOTS "${CMAKE_BINARY_DIR}/tests/ui/screenshots" ABSOLUTE)
foreach(source ${WSI_UI_REGISTER_TESTS})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE wsi::ui Qt6::Test)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE WSI_TEST_TMP_DIR="${CMAKE_BINARY_DIR}/tests/ui/register/tmp"
                                             WSI_SCREENSHOT_DIR="${WSI_UI_REGISTER_SCREENSHOTS}")
  wsi_set_warnings(${name})
  wsi_precompile_shared(${name} WSI_UI_TEST_PCH QTEST)  # one PCH per folder (tests/ui/CMakeLists.txt)
  add_test(NAME ui.${name} COMMAND ${name})
  set_tests_properties(ui.${name} PROPERTIES TIMEOUT 300 LABELS ui ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endforeach()
