# cmake -DSOURCE=<folder> -P check_no_fast_dds.cmake
cmake_minimum_required(VERSION 3.25)
# Fails naming every #include <fastdds/...>, <fastrtps/...> or <fastcdr/...>
# under SOURCE. The layer probes cannot catch these: Fast DDS's headers are in
# the system include path every library sees.
file(GLOB_RECURSE files ${SOURCE}/*.hpp ${SOURCE}/*.cpp ${SOURCE}/*.h)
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
