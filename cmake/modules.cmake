# The modules of src/, one static library each, and the one-way graph between them: a module links
# (and may include) only the modules listed after DEPENDS and, through them, what those depend on.
# cmake/check_includes.cmake enforces the graph on every build: an #include against the direction of
# flow fails the build (target check_module_graph), and so does a folder of src/ that is not declared here.
#
#   pedroute_module(NAME [DEPENDS module...] [LIBS target...] [PRIVATE_LIBS target...])
function(pedroute_module name)
  cmake_parse_arguments(M "" "" "DEPENDS;LIBS;PRIVATE_LIBS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/${name}/*.cpp)
  add_library(pedroute_${name} STATIC ${sources})
  target_include_directories(pedroute_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  # No code reads errno after a math call; without it GCC inlines sqrt without a libm fallback branch.
  target_compile_options(pedroute_${name} PRIVATE -fno-math-errno)
  list(TRANSFORM M_DEPENDS PREPEND pedroute_ OUTPUT_VARIABLE dep_targets)
  target_link_libraries(pedroute_${name} PUBLIC ${dep_targets} ${M_LIBS} PRIVATE ${M_PRIVATE_LIBS})
  set_property(GLOBAL APPEND PROPERTY PEDROUTE_MODULES ${name})
  set_property(GLOBAL PROPERTY PEDROUTE_MODULE_DEPENDS_${name} ${M_DEPENDS})
endfunction()

# In the order data flows: helpers (and the MPI ranks), geometry, fields, the pedestrian model, routes and the dynamic
# potential, the simulator, the assignment, the scenario that gathers every module's settings, the
# output files, the general study, the paper's case and the verification tests.
pedroute_module(common LIBS fmt::fmt TBB::tbb Threads::Threads)
# Replications spread over MPI ranks (docs/distributed.md): the only module that sees MPI.
pedroute_module(distributed PRIVATE_LIBS MPI::MPI_CXX)
pedroute_module(geometry DEPENDS common PRIVATE_LIBS Boost::headers)
pedroute_module(field DEPENDS geometry)
pedroute_module(render DEPENDS field PRIVATE_LIBS PkgConfig::CAIRO)
pedroute_module(model DEPENDS geometry)
pedroute_module(routes DEPENDS field)
pedroute_module(dynamic DEPENDS field model)
pedroute_module(sim DEPENDS dynamic model field)
pedroute_module(assign DEPENDS sim distributed)
pedroute_module(scenario DEPENDS assign routes sim PRIVATE_LIBS nlohmann_json::nlohmann_json)
pedroute_module(outputs DEPENDS scenario render PRIVATE_LIBS nlohmann_json::nlohmann_json SQLite::SQLite3)
pedroute_module(view DEPENDS outputs PRIVATE_LIBS nlohmann_json::nlohmann_json SQLite::SQLite3)
pedroute_module(study DEPENDS outputs view PRIVATE_LIBS nlohmann_json::nlohmann_json)
# The paper's case study (Roca et al. 2014): its reconstructed scenario and the calibration of its doors
# (cases/roca2014/ holds its scenario and study configuration).
pedroute_module(roca2014 DEPENDS study)
pedroute_module(verify DEPENDS study PRIVATE_LIBS nlohmann_json::nlohmann_json)

# Every module, for the CLI, the tests and the benchmarks.
get_property(PEDROUTE_MODULES GLOBAL PROPERTY PEDROUTE_MODULES)
add_library(pedroute_lib INTERFACE)
foreach(module IN LISTS PEDROUTE_MODULES)
  target_link_libraries(pedroute_lib INTERFACE pedroute_${module})
endforeach()

# The graph as data for the include check: one line "module: dependency dependency ..." per module.
set(graph "")
foreach(module IN LISTS PEDROUTE_MODULES)
  get_property(deps GLOBAL PROPERTY PEDROUTE_MODULE_DEPENDS_${module})
  string(REPLACE ";" " " deps "${deps}")
  string(APPEND graph "${module}: ${deps}\n")
endforeach()
file(WRITE ${CMAKE_BINARY_DIR}/module_graph.txt "${graph}")
file(GLOB_RECURSE PEDROUTE_MODULE_FILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.hpp ${PROJECT_SOURCE_DIR}/src/*.cpp)
set(PEDROUTE_CHECK_INCLUDES
    ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR}/src -DGRAPH_FILE=${CMAKE_BINARY_DIR}/module_graph.txt
    -P ${PROJECT_SOURCE_DIR}/cmake/check_includes.cmake)
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/module_graph.ok
                   COMMAND ${PEDROUTE_CHECK_INCLUDES}
                   COMMAND ${CMAKE_COMMAND} -E touch ${CMAKE_BINARY_DIR}/module_graph.ok
                   DEPENDS ${PEDROUTE_MODULE_FILES} ${CMAKE_BINARY_DIR}/module_graph.txt ${PROJECT_SOURCE_DIR}/cmake/check_includes.cmake
                   COMMENT "Checking that every #include follows the module graph (cmake/modules.cmake)")
add_custom_target(check_module_graph ALL DEPENDS ${CMAKE_BINARY_DIR}/module_graph.ok)
foreach(module IN LISTS PEDROUTE_MODULES)
  add_dependencies(pedroute_${module} check_module_graph)
endforeach()
