# The engine: no Qt, no rendering. Sources are picked up per folder (one folder per namespace).
file(GLOB_RECURSE WSI_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(wsistack_core STATIC ${WSI_CORE_SOURCES})
add_library(wsi::core ALIAS wsistack_core)
target_include_directories(wsistack_core PUBLIC ${CMAKE_SOURCE_DIR})
target_include_directories(wsistack_core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_link_libraries(wsistack_core
  PUBLIC ${OpenCV_LIBS} Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE PkgConfig::OPENSLIDE TIFF::TIFF)
target_compile_definitions(wsistack_core PUBLIC WSI_VERSION="${PROJECT_VERSION}")
wsi_set_warnings(wsistack_core)
