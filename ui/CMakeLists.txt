# The Qt 6 desktop application: the static library wsistack_ui (all widgets, namespace wsi::ui,
# one folder per part: main, view, roi, register, results, …) and the thin executable wsistack
# whose main() lives in app/gui. Qt 6 is found in cmake/Dependencies.cmake; Qt 5 must never be
# linked (no VTK Qt module, no opencv_highgui) — tests/ui checks ldd of the binary.
file(GLOB_RECURSE WSI_UI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(wsistack_ui STATIC ${WSI_UI_SOURCES} ${CMAKE_SOURCE_DIR}/resources/wsistack.qrc)
add_library(wsi::ui ALIAS wsistack_ui)
set_target_properties(wsistack_ui PROPERTIES AUTOMOC ON AUTORCC ON)
target_link_libraries(wsistack_ui PUBLIC wsi::core Qt6::Widgets Qt6::Gui Qt6::Core)
if(TARGET Qt6::Charts)
  target_link_libraries(wsistack_ui PUBLIC Qt6::Charts)
endif()
if(TARGET Qt6::Concurrent)
  target_link_libraries(wsistack_ui PUBLIC Qt6::Concurrent)
endif()
wsi_set_warnings(wsistack_ui)
wsi_precompile(wsistack_ui QT)
# Help ▸ User Guide falls back to the guide of the source tree the program was built from.
target_compile_definitions(wsistack_ui PRIVATE WSI_DOCS_SOURCE_DIR="${CMAKE_SOURCE_DIR}/docs")
# One Qt keyword style: Q_SIGNALS, Q_SLOTS, Q_EMIT (signals, slots and emit do not compile).
target_compile_definitions(wsistack_ui PUBLIC QT_NO_KEYWORDS)

file(GLOB WSI_GUI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/app/gui/*.cpp)
add_executable(wsistack ${WSI_GUI_SOURCES})
target_link_libraries(wsistack PRIVATE wsi::ui)
wsi_set_warnings(wsistack)
include(GNUInstallDirs)
install(TARGETS wsistack RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The 3D vessel view (ui/vessel3d): VTK's rendering modules in a QOpenGLWidget through our own
# bridge (never VTK's GUISupportQt, which is Qt 5). vtk_module_autoinit registers the OpenGL2
# object factories; without it the render window is silently black.
list(TRANSFORM WSI_VTK_RENDER_COMPONENTS PREPEND "VTK::" OUTPUT_VARIABLE WSI_VTK_RENDER_TARGETS)
target_link_libraries(wsistack_ui PUBLIC Qt6::OpenGL Qt6::OpenGLWidgets ${WSI_VTK_RENDER_TARGETS}
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::FiltersCore)
vtk_module_autoinit(TARGETS wsistack_ui MODULES ${WSI_VTK_RENDER_TARGETS})
target_link_libraries(wsistack_ui PUBLIC wsi::mesh)  # the surfaces are built by core/mesh
if(WSI_BUILD_BENCH)
  include(${CMAKE_SOURCE_DIR}/bench/Vessel3DFrameBench.cmake)  # the 3D view's frame benchmark
endif()
