find_package(benchmark REQUIRED)
# Kernel benchmarks (Google Benchmark): every bench/*_bench.cpp is linked into one binary.
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
if(BENCH_SOURCES)
  add_executable(pedroute_bench ${BENCH_SOURCES})
  target_link_libraries(pedroute_bench PRIVATE pedroute_lib benchmark::benchmark_main)
  target_compile_definitions(pedroute_bench PRIVATE PEDROUTE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  set_target_properties(pedroute_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()

# Stand-alone solver for the scikit-fmm comparison (bench/fmm_vs_skfmm.py).
add_executable(fmm_tool ${CMAKE_CURRENT_SOURCE_DIR}/fmm_tool.cpp)
target_link_libraries(fmm_tool PRIVATE pedroute_lib)
set_target_properties(fmm_tool PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# Door-capacity calibration sweep (docs/simulation.md; bench/wall_sweep.sh).
add_executable(wall_sweep ${CMAKE_CURRENT_SOURCE_DIR}/wall_sweep.cpp)
target_link_libraries(wall_sweep PRIVATE pedroute_lib)
set_target_properties(wall_sweep PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# Fundamental diagram in a periodic corridor (docs/simulation.md, "Fundamental diagram").
add_executable(fd_sweep ${CMAKE_CURRENT_SOURCE_DIR}/fd_sweep.cpp)
target_link_libraries(fd_sweep PRIVATE pedroute_lib)
set_target_properties(fd_sweep PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# rimea-16's verdict over disjoint seed sets (docs/verification.md, rimea-16).
add_executable(rimea16_seed_sets ${CMAKE_CURRENT_SOURCE_DIR}/rimea16_seed_sets.cpp)
target_link_libraries(rimea16_seed_sets PRIVATE pedroute_lib)
set_target_properties(rimea16_seed_sets PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
