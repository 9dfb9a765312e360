# Compiler settings for covernet's own targets (not for generated IDL code).
function(covernet_target_options target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
    -Wno-sign-conversion)
  if(COVERNET_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

if(COVERNET_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
