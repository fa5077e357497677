# No test may write into the source tree (issue 8), so a ctest run must leave `git status
# --porcelain` of the source tree as it found it. Two tests (check_source_tree.sh) bracket the
# suite, both RUN_SERIAL so that nothing else runs while they look:
#   hygiene.source_tree_snapshot   records the status first (setup of fixture pbx_source_tree)
#   hygiene.source_tree_unchanged  compares last (cleanup of pbx_source_tree) and fails on any
#                                  entry the run added; it also requires the snapshot's own
#                                  fixture, so that ctest -R on it alone takes a snapshot first
# Every test of this directory requires pbx_source_tree, and ctest starts a fixture's cleanup
# only when every test requiring the fixture has finished, with or without -j, failed tests
# included; ctest -R adds both tests to any subset. The call is deferred to the end of this
# directory's CMakeLists.txt, so the tests are found after every add_test, also those
# appended below the include of this file, and registered last. The GoogleTest tests exist
# only at ctest time: gtest_discover_tests gives them the fixture through its PROPERTIES.
function(pbx_add_source_tree_check)
  get_property(tests DIRECTORY PROPERTY TESTS)
  foreach(t IN LISTS tests)
    set_property(TEST ${t} APPEND PROPERTY FIXTURES_REQUIRED pbx_source_tree)
  endforeach()
  set(script ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/check_source_tree.sh)
  set(args ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/source_tree_before.txt)
  add_test(NAME hygiene.source_tree_snapshot COMMAND bash ${script} snapshot ${args})
  set_tests_properties(hygiene.source_tree_snapshot PROPERTIES
    FIXTURES_SETUP "pbx_source_tree;pbx_source_tree_snapshot" RUN_SERIAL TRUE TIMEOUT 60)
  add_test(NAME hygiene.source_tree_unchanged COMMAND bash ${script} check ${args})
  set_tests_properties(hygiene.source_tree_unchanged PROPERTIES
    FIXTURES_CLEANUP pbx_source_tree FIXTURES_REQUIRED pbx_source_tree_snapshot RUN_SERIAL TRUE TIMEOUT 60)
endfunction()
cmake_language(DEFER CALL pbx_add_source_tree_check)
