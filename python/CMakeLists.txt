# The `pedroute` Python module (docs/python.md), built against Debian's python3 (pybind11-dev,
# python3-numpy): `make python`, then PYTHONPATH=build/release/python.
find_package(pybind11 CONFIG REQUIRED)
# NO_EXTRAS: no link-time optimisation and no strip. With LTO the module was the slowest target of a
# build (a rebuild of it: 188 s wall on 2 cores, 33 s without); it only forwards to the libraries,
# which are optimised as for the CLI.
pybind11_add_module(pedroute_python MODULE NO_EXTRAS ${CMAKE_CURRENT_SOURCE_DIR}/module.cpp ${CMAKE_CURRENT_SOURCE_DIR}/run_result.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/simulation.cpp ${CMAKE_CURRENT_SOURCE_DIR}/study.cpp ${CMAKE_CURRENT_SOURCE_DIR}/verify.cpp)
set_target_properties(pedroute_python PROPERTIES OUTPUT_NAME pedroute LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(pedroute_python PRIVATE pedroute_lib)
# pybind11's own headers trip -Wpedantic on GCC 12 in places; they are system headers here.
target_include_directories(pedroute_python SYSTEM PRIVATE ${pybind11_INCLUDE_DIRS})
add_custom_command(TARGET pedroute_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/pedroute.pyi ${CMAKE_BINARY_DIR}/python/pedroute.pyi)
