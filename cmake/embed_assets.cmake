# cmake -DOUTPUT=header.hpp -DASSETS="a.html|b.js" -P embed_assets.cmake
# Writes a header with each asset as a raw string literal, so the binary
# serves the page without any file beside it.
string(REPLACE "|" ";" ASSETS "${ASSETS}")
set(body "#pragma once\n// Generated from common/web/assets by cmake/embed_assets.cmake; do not edit.\n#include <string_view>\nnamespace covernet::web::assets {\n")
foreach(asset IN LISTS ASSETS)
  get_filename_component(name "${asset}" NAME)
  string(MAKE_C_IDENTIFIER "${name}" id)
  file(READ "${asset}" content)
  string(FIND "${content}" ")covernet_asset\"" clash)
  if(NOT clash EQUAL -1)
    message(FATAL_ERROR "${asset} contains the raw-string delimiter")
  endif()
  string(APPEND body "inline constexpr std::string_view ${id} = R\"covernet_asset(${content})covernet_asset\";\n")
endforeach()
string(APPEND body "}  // namespace covernet::web::assets\n")
file(WRITE "${OUTPUT}.tmp" "${body}")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.tmp")
