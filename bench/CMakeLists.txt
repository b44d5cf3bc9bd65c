# Benchmarks are scripts (bench/*.sh) driving wsistack-cli; C++ micro-benchmarks go here.
# wsi-bench-tool: image export for the elastix baseline, real-data overlays and the landmark-free residual
# (bench/run.sh, bench/realdata.sh).
add_executable(wsi-bench-tool BenchTool.cpp RealDataTools.cpp)
# opencv_video for findTransformECC (the sub-pixel step of tile-residual); the bench tool only.
find_package(OpenCV 4 REQUIRED COMPONENTS video)
target_link_libraries(wsi-bench-tool PRIVATE wsi::core opencv_video)
wsi_set_warnings(wsi-bench-tool)
