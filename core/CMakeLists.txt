# The engine: no Qt, no rendering. Sources are picked up per folder (one folder per namespace).
file(GLOB_RECURSE WSI_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER WSI_CORE_SOURCES EXCLUDE REGEX "/core/mesh/")
add_library(wsistack_core STATIC ${WSI_CORE_SOURCES})
add_library(wsi::core ALIAS wsistack_core)
target_include_directories(wsistack_core PUBLIC ${CMAKE_SOURCE_DIR})
target_include_directories(wsistack_core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(wsistack_core
  PUBLIC ${OpenCV_LIBS} Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE PkgConfig::OPENSLIDE TIFF::TIFF JPEG::JPEG)
target_compile_definitions(wsistack_core PUBLIC WSI_VERSION="${PROJECT_VERSION}")
wsi_set_warnings(wsistack_core)
wsi_precompile(wsistack_core)

# core/mesh: masks -> volume -> surface with VTK (no rendering modules). A library of its own so
# that only the CLI, the GUI and their tests link VTK.
file(GLOB WSI_MESH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mesh/*.cpp)
if(WSI_MESH_SOURCES)
  add_library(wsistack_mesh STATIC ${WSI_MESH_SOURCES})
  add_library(wsi::mesh ALIAS wsistack_mesh)
  # vtkSmartPointer/vtkPolyData are in the API (VesselMesh.h): those two modules are PUBLIC.
  target_link_libraries(wsistack_mesh PUBLIC wsi::core VTK::CommonCore VTK::CommonDataModel
    PRIVATE VTK::CommonExecutionModel VTK::ImagingCore
            VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersModeling VTK::IOGeometry VTK::IOPLY
            VTK::IOXML)
  wsi_set_warnings(wsistack_mesh)
  wsi_precompile(wsistack_mesh)
endif()
