# covernet_web: the dashboard's HTTP server (cpp-httplib): the page at /, the
# live stream at /events, the state at /api/state. The page's files are
# compiled into the library (cmake/embed_assets.cmake), so nothing is
# installed beside the binary and nothing is fetched from the internet.
set(DASHBOARD_ASSETS
  ${CMAKE_CURRENT_SOURCE_DIR}/assets/index.html
  ${CMAKE_CURRENT_SOURCE_DIR}/assets/dashboard.css
  ${CMAKE_CURRENT_SOURCE_DIR}/assets/dashboard.js
)
set(ASSETS_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/web/dashboard_assets.hpp)
# A ';' would split the command line: the list travels '|'-separated.
string(REPLACE ";" "|" ASSET_LIST "${DASHBOARD_ASSETS}")
add_custom_command(
  OUTPUT ${ASSETS_HEADER}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${ASSETS_HEADER} -DASSETS=${ASSET_LIST}
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_assets.cmake
  DEPENDS ${DASHBOARD_ASSETS} ${PROJECT_SOURCE_DIR}/cmake/embed_assets.cmake
  COMMENT "Embedding the dashboard page"
  VERBATIM)
covernet_layer(NAME covernet_web DIR web
  SOURCES dashboard_server.cpp ${ASSETS_HEADER}
  DEPS covernet_dashboard
  LIBS PkgConfig::HTTPLIB Threads::Threads
)
target_include_directories(covernet_web PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
