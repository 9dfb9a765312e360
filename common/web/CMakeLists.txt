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
add_library(covernet_web STATIC dashboard_server.cpp ${ASSETS_HEADER})
target_include_directories(covernet_web PUBLIC ${PROJECT_SOURCE_DIR}/common
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(covernet_web PUBLIC covernet_core PkgConfig::HTTPLIB Threads::Threads)
covernet_target_options(covernet_web)
