# libFuzzer targets (issue 7), only with -DWSI_FUZZ=ON and clang: the project, params and
# transforms readers, the slide factory and the mask importer. The core library is instrumented
# for coverage (fuzzer-no-link) and ASan/UBSan so that the fuzzer sees into it. Seeds and runs:
# scripts/ci-sanitize.sh.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "WSI_FUZZ needs clang (configure with -DCMAKE_CXX_COMPILER=clang++)")
endif()
# Debug info comes from the build type (scripts/ci-sanitize.sh: line tables only).
set(WSI_FUZZ_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
target_compile_options(wsistack_core PRIVATE -fsanitize=fuzzer-no-link ${WSI_FUZZ_FLAGS})
target_link_options(wsistack_core INTERFACE -fsanitize=address,undefined)

foreach(name Project Params Transforms Slide MaskImport)
  string(TOLOWER ${name} lower)
  add_executable(fuzz_${lower} Fuzz${name}.cpp)
  target_link_libraries(fuzz_${lower} PRIVATE wsi::core)
  target_include_directories(fuzz_${lower} PRIVATE ${CMAKE_SOURCE_DIR})
  target_compile_options(fuzz_${lower} PRIVATE -fsanitize=fuzzer ${WSI_FUZZ_FLAGS})
  target_link_options(fuzz_${lower} PRIVATE -fsanitize=fuzzer ${WSI_FUZZ_FLAGS})
endforeach()
