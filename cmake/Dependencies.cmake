# Third-party libraries, all from Debian 12 packages (scripts/setup.sh installs them).
# Only the OpenCV modules we use: opencv_highgui links Qt 5 and must never be linked.
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs features2d calib3d flann)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(TIFF REQUIRED)
find_package(JPEG REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OPENSLIDE REQUIRED IMPORTED_TARGET openslide>=3.4)

if(WSI_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Charts Svg Test LinguistTools)
endif()

# VTK 9.1: only the modules we use. Debian's GUISupportQt is built against Qt 5 and must never be
# linked (the 3D view bridges Qt 6 and VTK itself, see ui/vessel3d). Debian's VTK config asks for
# MPI::MPI_C even for these modules; an empty imported target satisfies it without an MPI package.
if(NOT TARGET MPI::MPI_C)
  add_library(MPI::MPI_C INTERFACE IMPORTED)
endif()
set(WSI_VTK_MESH_COMPONENTS CommonCore CommonDataModel CommonExecutionModel ImagingCore
    FiltersCore FiltersGeneral FiltersModeling IOGeometry IOPLY IOXML)
set(WSI_VTK_RENDER_COMPONENTS RenderingCore RenderingOpenGL2 InteractionStyle RenderingFreeType
    RenderingAnnotation InteractionWidgets IOImage)
if(WSI_BUILD_GUI)
  find_package(VTK 9.1 REQUIRED COMPONENTS ${WSI_VTK_MESH_COMPONENTS} ${WSI_VTK_RENDER_COMPONENTS})
else()
  find_package(VTK 9.1 REQUIRED COMPONENTS ${WSI_VTK_MESH_COMPONENTS})
endif()
