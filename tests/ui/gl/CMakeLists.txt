# Tests of the 3D vessel view (QOpenGLWidget + VTK): they need a real GL context, so they run
# under Xvfb with the xcb platform (QOpenGLWidget crashes on the offscreen platform) and Mesa's
# software rasteriser. Screenshots go to the build's tests/ui/screenshots/ folder.
find_program(WSI_XVFB_RUN xvfb-run)
list(TRANSFORM WSI_VTK_RENDER_COMPONENTS PREPEND "VTK::" OUTPUT_VARIABLE WSI_VTK_RENDER_TARGETS)
file(GLOB WSI_UI_GL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/Vessel3D*Test.cpp)
foreach(source ${WSI_UI_GL_TESTS})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE wsi::ui Qt6::Test)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE WSI_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp"
                                             WSI_SCREENSHOT_DIR="${WSI_UI_SCREENSHOT_DIR}")
  vtk_module_autoinit(TARGETS ${name} MODULES ${WSI_VTK_RENDER_TARGETS})
  wsi_set_warnings(${name})
  wsi_precompile_shared(${name} WSI_UI_TEST_PCH QTEST)  # one PCH per folder (tests/ui/CMakeLists.txt)
  if(WSI_XVFB_RUN)
    add_test(NAME ui.${name} COMMAND ${WSI_XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:${name}>)
  else()
    add_test(NAME ui.${name} COMMAND ${name})
  endif()
  set_tests_properties(ui.${name} PROPERTIES LABELS "ui;gl" TIMEOUT 300
                       ENVIRONMENT "QT_QPA_PLATFORM=xcb;LIBGL_ALWAYS_SOFTWARE=1")
endforeach()
