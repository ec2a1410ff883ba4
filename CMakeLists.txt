cmake_minimum_required(VERSION 3.25)
project(pedroute VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the simulator is only useful fast.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

add_compile_options(-Wall -Wextra -Wpedantic -Werror)

# The fuzz build (preset "fuzz", clang) holds only the libFuzzer targets: fuzz/CMakeLists.txt.
option(PEDROUTE_FUZZ "Build only the libFuzzer targets (needs clang)" OFF)
if(PEDROUTE_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(TBB REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(Threads REQUIRED)
# Distributed replications (src/distributed/): Open MPI from Debian; the binary runs without mpirun too.
find_package(MPI REQUIRED COMPONENTS CXX)

# Position-independent: the libraries also go into the Python module (python/). Without semantic
# interposition, calls inside a library are direct and inlinable as under -fPIE (the executables'
# default), so the simulator pays nothing for it.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-fno-semantic-interposition)
# One static library per folder of src/, linked one way (cmake/modules.cmake, docs/architecture.md).
include(cmake/modules.cmake)
include(cmake/viewer_assets.cmake)  # the viewer page (src/view/web) as a generated header

file(GLOB PEDROUTE_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/apps/pedroute/*.cpp)
add_executable(pedroute ${PEDROUTE_APP_SOURCES})
target_link_libraries(pedroute PRIVATE pedroute_lib CLI11::CLI11 nlohmann_json::nlohmann_json)
set_target_properties(pedroute PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# Python module over the library (python/, docs/python.md). Debian's interpreter, not one found
# earlier on PATH (a pyenv shim would lack Debian's NumPy and pybind11).
if(EXISTS /usr/bin/python3 AND NOT DEFINED Python_EXECUTABLE)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
add_subdirectory(python)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()

option(PEDROUTE_BENCH "Build benchmarks" ON)
if(PEDROUTE_BENCH)
  add_subdirectory(bench)
endif()
