# Warnings for the project's own targets only (third-party headers are SYSTEM includes).
function(wsi_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wnon-virtual-dtor
    $<$<CXX_COMPILER_ID:GNU>:-Wshadow=local> $<$<CXX_COMPILER_ID:Clang>:-Wshadow-uncaptured-local>
    # GCC 12 reports false -Wrestrict positives inside libstdc++ string concatenation (GCC bug 105329).
    $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
  if(WSI_PCH AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    # With precompiled headers GCC 12 no longer hides its middle-end string warnings inside inlined
    # libstdc++ code (std::string operator+ / insert), and reports false -Warray-bounds and
    # -Wstringop-overflow/-overread positives there (core/io/OpenSlideSource.cpp, core/export/GeoJson.cpp;
    # without the PCH they are silent). Real overflows are the sanitizer build's job (clang, ASan).
    target_compile_options(${target} PRIVATE -Wno-array-bounds -Wno-stringop-overflow -Wno-stringop-overread)
  endif()
  if(WSI_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(WSI_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()
