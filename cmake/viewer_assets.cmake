# The trajectory viewer's page (src/view/web/: HTML template, CSS, JavaScript) compiled into the
# binary as string literals, so `pedroute view` writes self-contained pages with nothing to install.
# Included by the top-level CMakeLists.txt after the modules (cmake/modules.cmake) are defined.
set(VIEWER_WEB_DIR ${CMAKE_SOURCE_DIR}/src/view/web)
set(VIEWER_WEB_FILES ${VIEWER_WEB_DIR}/viewer.html ${VIEWER_WEB_DIR}/viewer.css ${VIEWER_WEB_DIR}/viewer.js)
set(VIEWER_ASSETS_HEADER ${CMAKE_BINARY_DIR}/generated/view/web_assets.hpp)
add_custom_command(
  OUTPUT ${VIEWER_ASSETS_HEADER}
  COMMAND ${CMAKE_COMMAND} -DWEB_DIR=${VIEWER_WEB_DIR} -DOUT=${VIEWER_ASSETS_HEADER}
          -P ${CMAKE_SOURCE_DIR}/cmake/embed_viewer_assets.cmake
  DEPENDS ${VIEWER_WEB_FILES} ${CMAKE_SOURCE_DIR}/cmake/embed_viewer_assets.cmake
  COMMENT "Embedding the viewer page (src/view/web)")
target_sources(pedroute_view PRIVATE ${VIEWER_ASSETS_HEADER})
target_include_directories(pedroute_view PRIVATE ${CMAKE_BINARY_DIR}/generated)
