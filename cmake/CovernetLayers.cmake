# Layers the build enforces (docs/architecture.md, "Layers").
#
# covernet_layer(NAME <target> DIR <folder under common/> SOURCES <files...>
#                [DEPS <layers...>] [LIBS <other libraries...>])
# makes the static library <target> for common/<DIR>. Its only include root
# is build/layers/<target>/, which holds symlinks to common/<DIR> and to the
# folders of the layers it depends on (directly or through them), at the same
# paths as in common/. An include of any other folder, e.g. "area/..." from
# core/dtn, is not found: the include fails to compile.
#
# A layer's DEPS must be defined before it (add_subdirectory order is bottom-up).
# covernet_layers_link() must run after the last layer: it makes the symlinks
# and writes build/layers/graph.txt for the include check (tests/layers).

set(COVERNET_LAYER_ROOT ${CMAKE_BINARY_DIR}/layers)

function(covernet_layer)
  cmake_parse_arguments(L "" "NAME;DIR" "SOURCES;DEPS;LIBS" ${ARGN})
  if(NOT L_NAME OR NOT L_DIR)
    message(FATAL_ERROR "covernet_layer: NAME and DIR are required")
  endif()
  set(closure ${L_DIR})
  foreach(dep IN LISTS L_DEPS)
    get_property(dep_dirs GLOBAL PROPERTY COVERNET_LAYER_CLOSURE_${dep})
    if(NOT dep_dirs)
      message(FATAL_ERROR "covernet_layer ${L_NAME}: dependency ${dep} is not a layer defined before it")
    endif()
    list(APPEND closure ${dep_dirs})
  endforeach()
  list(REMOVE_DUPLICATES closure)
  set_property(GLOBAL PROPERTY COVERNET_LAYER_CLOSURE_${L_NAME} ${closure})
  set_property(GLOBAL APPEND PROPERTY COVERNET_LAYERS ${L_NAME})
  set_property(GLOBAL APPEND PROPERTY COVERNET_LAYER_DIRS ${L_DIR})
  set_property(GLOBAL PROPERTY COVERNET_LAYER_DIR_${L_NAME} ${L_DIR})

  if(L_SOURCES)
    add_library(${L_NAME} STATIC ${L_SOURCES})
    target_include_directories(${L_NAME} PUBLIC ${COVERNET_LAYER_ROOT}/${L_NAME})
    target_link_libraries(${L_NAME} PUBLIC ${L_DEPS} ${L_LIBS})
    covernet_target_options(${L_NAME})
  else()  # headers only
    add_library(${L_NAME} INTERFACE)
    target_include_directories(${L_NAME} INTERFACE ${COVERNET_LAYER_ROOT}/${L_NAME})
    target_link_libraries(${L_NAME} INTERFACE ${L_DEPS} ${L_LIBS})
  endif()
endfunction()

# Links every entry of common/<dir> except sub-folders that are layers of their own.
function(covernet_link_layer_dir root dir layer_dirs)
  set(source ${PROJECT_SOURCE_DIR}/common/${dir})
  file(GLOB entries LIST_DIRECTORIES true CONFIGURE_DEPENDS ${source}/*)
  file(MAKE_DIRECTORY ${root}/${dir})
  foreach(entry IN LISTS entries)
    file(RELATIVE_PATH relative ${PROJECT_SOURCE_DIR}/common ${entry})
    get_filename_component(entry_name ${entry} NAME)
    if(relative IN_LIST layer_dirs OR entry_name STREQUAL "CMakeLists.txt")
      continue()
    endif()
    file(CREATE_LINK ${entry} ${root}/${relative} SYMBOLIC)
  endforeach()
endfunction()

function(covernet_layers_link)
  get_property(layers GLOBAL PROPERTY COVERNET_LAYERS)
  get_property(layer_dirs GLOBAL PROPERTY COVERNET_LAYER_DIRS)
  set(graph "")
  foreach(layer IN LISTS layers)
    get_property(closure GLOBAL PROPERTY COVERNET_LAYER_CLOSURE_${layer})
    get_property(dir GLOBAL PROPERTY COVERNET_LAYER_DIR_${layer})
    set(root ${COVERNET_LAYER_ROOT}/${layer})
    file(REMOVE_RECURSE ${root})
    foreach(d IN LISTS closure)
      covernet_link_layer_dir(${root} ${d} "${layer_dirs}")
    endforeach()
    list(JOIN closure " " allowed)
    string(APPEND graph "${dir}: ${allowed}\n")
  endforeach()
  file(WRITE ${COVERNET_LAYER_ROOT}/graph.txt "${graph}")
endfunction()
