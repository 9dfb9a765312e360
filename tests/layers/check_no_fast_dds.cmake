# cmake "-DSOURCE=<folder>[;<folder>...]" -P check_no_fast_dds.cmake
cmake_minimum_required(VERSION 3.25)
# Fails naming every #include <fastdds/...>, <fastrtps/...> or <fastcdr/...>
# under SOURCE. The layer probes cannot catch these: Fast DDS's headers are in
# the system include path every library sees.
set(files "")
foreach(dir IN LISTS SOURCE)
  file(GLOB_RECURSE found ${dir}/*.hpp ${dir}/*.cpp ${dir}/*.h)
  list(FILTER found EXCLUDE REGEX "/node_modules/")
  list(APPEND files ${found})
endforeach()
set(violations "")
foreach(file IN LISTS files)
  file(STRINGS ${file} includes REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"](fastdds|fastrtps|fastcdr)/")
  foreach(include IN LISTS includes)
    string(APPEND violations "  ${file}: ${include}\n")
  endforeach()
endforeach()
if(violations)
  message(FATAL_ERROR "Fast DDS includes where none may be:\n${violations}")
endif()
list(LENGTH files n)
message(STATUS "${n} files in ${SOURCE} include no Fast DDS header")
