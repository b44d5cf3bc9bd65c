find_package(GTest REQUIRED)
include(GoogleTest)

# Core unit tests: one binary, sources mirror core/ (tests/core/<folder>/*Test.cpp).
file(GLOB_RECURSE WSI_CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_executable(wsistack_core_tests ${WSI_CORE_TEST_SOURCES})
target_link_libraries(wsistack_core_tests PRIVATE wsi::core wsi::mesh GTest::gtest GTest::gtest_main TIFF::TIFF)
target_include_directories(wsistack_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# Real slides live beside the checkout (../shared/data); tests skip with a message when absent.
get_filename_component(WSI_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data" ABSOLUTE)
target_compile_definitions(wsistack_core_tests PRIVATE WSI_SHARED_DATA_DIR="${WSI_SHARED_DATA}"
                                                       WSI_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp")
wsi_set_warnings(wsistack_core_tests)
wsi_precompile(wsistack_core_tests GTEST)
gtest_discover_tests(wsistack_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# End-to-end CLI tests: shell scripts in tests/cli, each a ctest.
file(GLOB WSI_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
list(FILTER WSI_CLI_TESTS EXCLUDE REGEX "/lib\\.sh$")
foreach(script ${WSI_CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli.${name} COMMAND bash ${script} $<TARGET_FILE:wsistack-cli> ${CMAKE_CURRENT_BINARY_DIR}/cli-${name})
  set_tests_properties(cli.${name} PROPERTIES TIMEOUT 900 LABELS cli)
endforeach()

# The sources follow .clang-format (issue 16).
add_test(NAME style.clang_format COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/style/clang_format.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(style.clang_format PROPERTIES TIMEOUT 300 LABELS style SKIP_RETURN_CODE 77)

# Robustness: bad-input corpus, fault injection (issue 7).
add_subdirectory(robust)

# Qt tests of the desktop application (one executable per tests/ui/*Test.cpp).
if(WSI_BUILD_GUI)
  add_subdirectory(ui)
endif()

# The cohort workflow (Snakemake, issue 15): tests/workflow/*.sh, each a ctest labelled workflow;
# the SLURM one starts a private one-node SLURM (root). Both run -j 2 workloads: 2 processors.
file(GLOB WSI_WORKFLOW_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/workflow/*.sh)
list(FILTER WSI_WORKFLOW_TESTS EXCLUDE REGEX "_lib\\.sh$")
foreach(script ${WSI_WORKFLOW_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME workflow.${name} COMMAND bash ${script} $<TARGET_FILE:wsistack-cli> ${CMAKE_CURRENT_BINARY_DIR}/workflow-${name})
  set_tests_properties(workflow.${name} PROPERTIES TIMEOUT 600 LABELS workflow SKIP_RETURN_CODE 77 PROCESSORS 2)
endforeach()
