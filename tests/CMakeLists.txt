find_package(GTest REQUIRED)
include(GoogleTest)

# Unit tests: fast, every file tests/unit/*.cpp. Validation tests: slow physical checks with many runs,
# every file tests/validation/*.cpp, under the ctest label "validation" (CI runs them too).
file(GLOB UNIT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
# A full disk for the write-failure tests, preloaded into the CLI (tests/support/full_disk_preload.cpp).
add_library(pedroute_full_disk MODULE ${CMAKE_CURRENT_SOURCE_DIR}/support/full_disk_preload.cpp)
target_link_libraries(pedroute_full_disk PRIVATE ${CMAKE_DL_LIBS})

add_executable(pedroute_unit_tests ${UNIT_SOURCES})
target_link_libraries(pedroute_unit_tests PRIVATE pedroute_lib GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(pedroute_unit_tests PRIVATE
  PEDROUTE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  PEDROUTE_CLI="$<TARGET_FILE:pedroute>"
  PEDROUTE_FULL_DISK_LIB="$<TARGET_FILE:pedroute_full_disk>")
add_dependencies(pedroute_unit_tests pedroute pedroute_full_disk)
gtest_discover_tests(pedroute_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

file(GLOB VALIDATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/validation/*.cpp)
if(VALIDATION_SOURCES)
  add_executable(pedroute_validation_tests ${VALIDATION_SOURCES})
  target_link_libraries(pedroute_validation_tests PRIVATE pedroute_lib GTest::gtest_main nlohmann_json::nlohmann_json)
  target_compile_definitions(pedroute_validation_tests PRIVATE
    PEDROUTE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    PEDROUTE_CLI="$<TARGET_FILE:pedroute>")
  add_dependencies(pedroute_validation_tests pedroute)
  gtest_discover_tests(pedroute_validation_tests PROPERTIES LABELS validation DISCOVERY_TIMEOUT 60)
endif()

# Distributed replications under mpirun: outputs identical to one process (tests/mpi/).
add_test(NAME mpi_replications_identical
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi/mpi_identical.sh $<TARGET_FILE:pedroute> ${MPIEXEC_EXECUTABLE} ${CMAKE_SOURCE_DIR})
set_tests_properties(mpi_replications_identical PROPERTIES LABELS "validation;mpi" TIMEOUT 600)

# The Python API (python/, docs/python.md) with pytest, against Debian's python3.
add_test(NAME python_api COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
set_tests_properties(python_api PROPERTIES LABELS "python;validation" TIMEOUT 900
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PEDROUTE_BIN=$<TARGET_FILE:pedroute>;PEDROUTE_SOURCE_DIR=${CMAKE_SOURCE_DIR}")

# The trajectory viewer in headless Chromium (tests/browser/viewer_test.py, label "browser"): it
# fails, never skips, when chromium, chromedriver or python3-selenium is missing (scripts/setup).
add_test(NAME viewer_in_browser
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/browser/viewer_test.py $<TARGET_FILE:pedroute>
                 ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/viewer_test)
set_tests_properties(viewer_in_browser PROPERTIES LABELS browser TIMEOUT 300)

# Fuzzing in the quick CI run: fuzz/run.sh builds the clang targets (preset "fuzz", the parser and the
# run), replays each one's committed regressions and fuzzes it about 45 s from the seed corpus with a
# fresh seed, which it prints (docs/robustness.md).
add_test(NAME fuzz_scenario_quick COMMAND ${CMAKE_SOURCE_DIR}/fuzz/run.sh quick)
set_tests_properties(fuzz_scenario_quick PROPERTIES LABELS fuzz TIMEOUT 900)

# The module graph (cmake/modules.cmake): the real tree follows it, and the check rejects a fixture
# whose lower module includes a higher one (so the check can fail: the test passes only on that violation's message).
add_test(NAME module_graph.includes_follow_the_graph COMMAND ${PEDROUTE_CHECK_INCLUDES})
add_test(NAME module_graph.rejects_a_backward_include
         COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/fixtures/module_graph_backward/src
                 -DGRAPH_FILE=${CMAKE_CURRENT_SOURCE_DIR}/fixtures/module_graph_backward/graph.txt
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_includes.cmake)
set_tests_properties(module_graph.rejects_a_backward_include PROPERTIES
                     PASS_REGULAR_EXPRESSION "src/low/low.hpp: #include \"high/high.hpp\": module low may include only low")
# docs/architecture.md draws the graph the build defines (and the check fails on a map that lies).
add_test(NAME module_graph.architecture_doc_matches_the_build
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/cmake/check_architecture_doc.py
                 ${PROJECT_SOURCE_DIR}/docs/architecture.md ${CMAKE_BINARY_DIR}/module_graph.txt)
add_test(NAME module_graph.architecture_doc_check_rejects_a_wrong_map
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/cmake/check_architecture_doc.py
                 ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/architecture_doc_wrong/architecture.md
                 ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/architecture_doc_wrong/module_graph.txt)
set_tests_properties(module_graph.architecture_doc_check_rejects_a_wrong_map PROPERTIES
                     PASS_REGULAR_EXPRESSION "low: docs say \\['high'\\], the build says \\[\\]")
set_tests_properties(module_graph.includes_follow_the_graph module_graph.rejects_a_backward_include
                     module_graph.architecture_doc_matches_the_build module_graph.architecture_doc_check_rejects_a_wrong_map
                     PROPERTIES LABELS unit)
