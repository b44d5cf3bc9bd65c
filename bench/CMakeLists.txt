# Benchmarks are scripts (bench/*.sh) driving wsistack-cli; C++ micro-benchmarks go here.
# wsi-bench-tool: image export for the elastix baseline and real-data overlays (bench/run.sh).
add_executable(wsi-bench-tool BenchTool.cpp)
target_link_libraries(wsi-bench-tool PRIVATE wsi::core)
wsi_set_warnings(wsi-bench-tool)
