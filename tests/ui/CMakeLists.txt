# Qt Test executables, one per tests/ui/*Test.cpp, run offscreen (no GL needed for issue 4).
# Screenshots go to the build's tests/ui/screenshots/ folder.
file(GLOB WSI_UI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Test.cpp)
set(WSI_UI_SCREENSHOT_DIR ${CMAKE_CURRENT_BINARY_DIR}/screenshots)
foreach(source ${WSI_UI_TESTS})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE wsi::ui Qt6::Test)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR})
  get_filename_component(WSI_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data" ABSOLUTE)
  target_compile_definitions(${name} PRIVATE WSI_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp"
                                             WSI_SHARED_DATA_DIR="${WSI_SHARED_DATA}"
                                             WSI_SCREENSHOT_DIR="${WSI_UI_SCREENSHOT_DIR}"
                                             WSI_TRANSLATIONS_SOURCE_DIR="${CMAKE_SOURCE_DIR}/translations")
  wsi_set_warnings(${name})
  # The folder's first Qt test owns the PCH the others reuse (cmake/Pch.cmake). One per folder:
  # Qt Test defines QT_TESTCASE_BUILDDIR, the folder, which the PCH must match.
  wsi_precompile_shared(${name} WSI_UI_TEST_PCH QTEST)
  add_test(NAME ui.${name} COMMAND ${name})
  set_tests_properties(ui.${name} PROPERTIES TIMEOUT 300 LABELS ui ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endforeach()

# No Qt 5 library may end up in the GUI process (VTK's Qt module and opencv_highgui pull it in).
add_test(NAME ui.LddNoQt5 COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:wsistack> -P ${CMAKE_CURRENT_SOURCE_DIR}/LddTest.cmake)
set_tests_properties(ui.LddNoQt5 PROPERTIES LABELS ui TIMEOUT 60)

# The register/results widgets' tests (ui/register, ui/results) live in their own folder.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/register/CMakeLists.txt)
  add_subdirectory(register)
endif()

# The 3D view's GL tests (ui/vessel3d) run under xvfb-run with the xcb platform.
add_subdirectory(gl)
