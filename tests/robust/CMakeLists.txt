# Robustness tests (issue 7): a bad-input corpus generated at test time into the build tree,
# gtests of the core API against it (own executable, not part of wsistack_core_tests), CLI scripts,
# fault injection. Labels: robust (all), sanitize (the subset scripts/ci-sanitize.sh runs).
set(WSI_ROBUST_CORPUS ${CMAKE_CURRENT_BINARY_DIR}/bad-corpus)
set(WSI_ROBUST_TMP ${CMAKE_CURRENT_BINARY_DIR}/tmp)

add_library(wsistack_bad_corpus_lib STATIC BadCorpus.cpp BadResults.cpp)
target_link_libraries(wsistack_bad_corpus_lib PUBLIC wsi::core TIFF::TIFF)
target_include_directories(wsistack_bad_corpus_lib PUBLIC ${CMAKE_SOURCE_DIR})
wsi_set_warnings(wsistack_bad_corpus_lib)

add_executable(wsistack_bad_corpus MakeBadCorpus.cpp)
target_link_libraries(wsistack_bad_corpus PRIVATE wsistack_bad_corpus_lib)
wsi_set_warnings(wsistack_bad_corpus)

file(GLOB WSI_ROBUST_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Test.cpp)
add_executable(wsistack_robust_tests RobustMain.cpp ${WSI_ROBUST_TEST_SOURCES})
target_link_libraries(wsistack_robust_tests PRIVATE wsistack_bad_corpus_lib GTest::gtest Threads::Threads)
target_compile_definitions(wsistack_robust_tests PRIVATE WSI_ROBUST_CORPUS_DIR="${WSI_ROBUST_CORPUS}"
                                                         WSI_TEST_TMP_DIR="${WSI_ROBUST_TMP}")
wsi_set_warnings(wsistack_robust_tests)
wsi_precompile(wsistack_robust_tests GTEST)

add_test(NAME robust.corpus COMMAND wsistack_bad_corpus ${WSI_ROBUST_CORPUS})
set_tests_properties(robust.corpus PROPERTIES FIXTURES_SETUP robust_corpus LABELS "robust;sanitize" TIMEOUT 300)

# One ctest per group (not per gtest case) so that the log holds the whole case table.
add_test(NAME robust.core_badinput COMMAND wsistack_robust_tests --gtest_filter=BadInput*)
add_test(NAME robust.core_faults COMMAND wsistack_robust_tests --gtest_filter=Fault*)
set_tests_properties(robust.core_badinput robust.core_faults PROPERTIES FIXTURES_REQUIRED robust_corpus
                     LABELS "robust;sanitize" TIMEOUT 900)

foreach(name cli_bad_input cli_faults)
  add_test(NAME robust.${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${name}.sh $<TARGET_FILE:wsistack-cli>
                                       ${CMAKE_CURRENT_BINARY_DIR}/${name} ${WSI_ROBUST_CORPUS})
  set_tests_properties(robust.${name} PROPERTIES FIXTURES_REQUIRED robust_corpus LABELS "robust;sanitize" TIMEOUT 900)
endforeach()
