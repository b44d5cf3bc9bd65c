# wsi-vessel3d-frame-bench: frame time of the 3D vessel view while rotating (run by hand under
# xvfb-run, not a ctest). Included from ui/CMakeLists.txt because it needs the GUI library.
add_executable(wsi-vessel3d-frame-bench ${CMAKE_SOURCE_DIR}/bench/Vessel3DFrameBench.cpp)
target_link_libraries(wsi-vessel3d-frame-bench PRIVATE wsi::ui)
target_include_directories(wsi-vessel3d-frame-bench PRIVATE ${CMAKE_SOURCE_DIR})
vtk_module_autoinit(TARGETS wsi-vessel3d-frame-bench MODULES ${WSI_VTK_RENDER_TARGETS})
set_target_properties(wsi-vessel3d-frame-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
wsi_set_warnings(wsi-vessel3d-frame-bench)
