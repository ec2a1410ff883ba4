# libFuzzer targets, with AddressSanitizer and UBSan (clang only: `cmake --preset fuzz`; fuzz/run.sh
# builds and runs them; docs/robustness.md): the scenario parser and validator, and the run.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "PEDROUTE_FUZZ needs clang: cmake --preset fuzz")
endif()
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)

# What parse_scenario() reaches: the scenario file and the geometry, grid and model code it validates
# with — not the whole library, so that the instrumented build stays short.
set(FUZZ_LIBRARY_SOURCES
  ${CMAKE_SOURCE_DIR}/src/scenario/scenario.cpp
  ${CMAKE_SOURCE_DIR}/src/scenario/json_reader.cpp
  ${CMAKE_SOURCE_DIR}/src/scenario/scenario_error.cpp
  ${CMAKE_SOURCE_DIR}/src/scenario/suggestion.cpp
  ${CMAKE_SOURCE_DIR}/src/scenario/validate.cpp
  ${CMAKE_SOURCE_DIR}/src/scenario/grid_limits.cpp
  ${CMAKE_SOURCE_DIR}/src/common/files.cpp
  ${CMAKE_SOURCE_DIR}/src/assign/assignment_settings.cpp
  ${CMAKE_SOURCE_DIR}/src/dynamic/dynamic_settings.cpp
  ${CMAKE_SOURCE_DIR}/src/geometry/geometry.cpp
  ${CMAKE_SOURCE_DIR}/src/geometry/cleanup.cpp
  ${CMAKE_SOURCE_DIR}/src/geometry/wall_index.cpp
  ${CMAKE_SOURCE_DIR}/src/field/grid.cpp
  ${CMAKE_SOURCE_DIR}/src/field/grid_size.cpp
  ${CMAKE_SOURCE_DIR}/src/field/reachable_cells.cpp
  ${CMAKE_SOURCE_DIR}/src/model/parameters.cpp
  ${CMAKE_SOURCE_DIR}/src/model/pedestrian_type.cpp
  ${CMAKE_SOURCE_DIR}/src/model/model_settings.cpp)
set(FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)

add_executable(pedroute_scenario_fuzzer ${CMAKE_CURRENT_SOURCE_DIR}/scenario_fuzzer.cpp ${FUZZ_LIBRARY_SOURCES})
target_include_directories(pedroute_scenario_fuzzer PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_compile_options(pedroute_scenario_fuzzer PRIVATE ${FUZZ_FLAGS} -g -O1 -fno-math-errno)
target_link_options(pedroute_scenario_fuzzer PRIVATE ${FUZZ_FLAGS})
target_link_libraries(pedroute_scenario_fuzzer PRIVATE Boost::headers nlohmann_json::nlohmann_json fmt::fmt)
set_target_properties(pedroute_scenario_fuzzer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# The run adds the simulator and what it builds its world with (the parser's files are in the list).
find_package(TBB REQUIRED)
file(GLOB FUZZ_RUN_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_SOURCE_DIR}/src/sim/*.cpp ${CMAKE_SOURCE_DIR}/src/dynamic/*.cpp ${CMAKE_SOURCE_DIR}/src/model/*.cpp
  ${CMAKE_SOURCE_DIR}/src/field/*.cpp ${CMAKE_SOURCE_DIR}/src/geometry/*.cpp
  ${CMAKE_SOURCE_DIR}/src/common/apportion.cpp ${CMAKE_SOURCE_DIR}/src/common/statistics.cpp)
list(APPEND FUZZ_RUN_SOURCES ${FUZZ_LIBRARY_SOURCES})
list(REMOVE_DUPLICATES FUZZ_RUN_SOURCES)
add_executable(pedroute_run_fuzzer ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.cpp ${FUZZ_RUN_SOURCES})
target_include_directories(pedroute_run_fuzzer PRIVATE ${CMAKE_SOURCE_DIR}/src)
# Without comparison tracing: in the fields' and the model's loops it cost a fifth of the time and
# guides nothing (the mutator sets the values); edge coverage stays.
target_compile_options(pedroute_run_fuzzer PRIVATE ${FUZZ_FLAGS} -fno-sanitize-coverage=trace-cmp -g -O1 -fno-math-errno)
target_link_options(pedroute_run_fuzzer PRIVATE ${FUZZ_FLAGS})
target_link_libraries(pedroute_run_fuzzer PRIVATE Boost::headers nlohmann_json::nlohmann_json fmt::fmt TBB::tbb)
set_target_properties(pedroute_run_fuzzer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
