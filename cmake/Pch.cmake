# Precompiled headers (issue 16: the first build on a 2-core machine). The third-party headers most
# translation units parse — the standard library, OpenCV core/imgproc, Eigen, nlohmann json, CLI11,
# Qt Widgets, GoogleTest, Qt Test — are compiled once per target instead of once per file (CLI11
# alone costs 7 s per file, Qt Widgets 2.5 s). The Qt test executables have one source each: those
# of one folder share one PCH (REUSE_FROM the first of them) since a PCH of their own would cost
# more than it saves. A PCH only adds headers in front of each file; the code must still include
# what it uses (WSI_PCH=OFF builds without).
option(WSI_PCH "Precompile the common third-party headers" ON)

set(WSI_PCH_STD <algorithm> <array> <chrono> <cmath> <cstdint> <cstdio> <filesystem> <functional>
  <limits> <map> <memory> <optional> <sstream> <string> <utility> <vector>)
set(WSI_PCH_CORE ${WSI_PCH_STD} <opencv2/core.hpp> <opencv2/imgproc.hpp> <Eigen/Core> <nlohmann/json.hpp>)
set(WSI_PCH_QT <QtCore/QtCore> <QtGui/QtGui> <QtWidgets/QtWidgets>)

# wsi_precompile_shared(TARGET OWNER_VAR KIND…): the first target of a directory (OWNER_VAR unset
# there) gets the PCH of KIND; the next ones of the same directory reuse it.
macro(wsi_precompile_shared target owner_var)
  if(NOT ${owner_var} OR NOT ${owner_var}_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
    set(${owner_var} ${target})
    set(${owner_var}_DIR ${CMAKE_CURRENT_SOURCE_DIR})
    wsi_precompile(${target} ${ARGN})
  else()
    wsi_precompile(${target} REUSE_FROM ${${owner_var}})
  endif()
endmacro()

# wsi_precompile(TARGET [CLI] [QT] [GTEST] [QTEST] [REUSE_FROM OTHER])
function(wsi_precompile target)
  if(NOT WSI_PCH)
    return()
  endif()
  cmake_parse_arguments(PCH "CLI;QT;GTEST;QTEST" "REUSE_FROM" "" ${ARGN})
  if(PCH_REUSE_FROM)
    target_precompile_headers(${target} REUSE_FROM ${PCH_REUSE_FROM})
    return()
  endif()
  set(headers ${WSI_PCH_CORE})
  if(PCH_CLI)
    list(APPEND headers <CLI/CLI.hpp>)
  endif()
  if(PCH_QT OR PCH_QTEST)
    list(APPEND headers ${WSI_PCH_QT})
  endif()
  if(PCH_GTEST)
    list(APPEND headers <gtest/gtest.h>)
  endif()
  if(PCH_QTEST)
    list(APPEND headers <QtTest/QtTest>)
  endif()
  target_precompile_headers(${target} PRIVATE ${headers})
endfunction()
