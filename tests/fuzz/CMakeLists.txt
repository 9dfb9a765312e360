# libFuzzer targets for covernet's input readers, a project of its own because
# they need clang (-fsanitize=fuzzer) while the main build uses the default
# compiler. Driven by run_fuzz.sh (which the `fuzz_short` ctest calls):
#   CXX=clang++ cmake -S tests/fuzz -B build-fuzz && cmake --build build-fuzz
# Each target is built with ASan + UBSan; the core sources it needs are
# compiled again here with the same flags.
cmake_minimum_required(VERSION 3.25)
project(covernet_fuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (libFuzzer): CXX=clang++ cmake -S tests/fuzz ...")
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

get_filename_component(COVERNET_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)

find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)
find_program(FASTDDSGEN fastddsgen REQUIRED)

set(SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
add_compile_options(${SANITIZE} -fsanitize=fuzzer-no-link)
add_link_options(${SANITIZE})

# The core and the mission kinds (without their DDS processes), as the real
# build has them; the linker keeps what each target uses.
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS ${COVERNET_ROOT}/common/core/*.cpp
  ${COVERNET_ROOT}/common/area/*.cpp ${COVERNET_ROOT}/common/ropeway/*.cpp ${COVERNET_ROOT}/common/scatter/*.cpp)
list(FILTER CORE_SOURCES EXCLUDE REGEX "/process/")
add_library(fuzz_core STATIC ${CORE_SOURCES})
target_include_directories(fuzz_core PUBLIC ${COVERNET_ROOT}/common)
target_link_libraries(fuzz_core PUBLIC yaml-cpp nlohmann_json::nlohmann_json Eigen3::Eigen SQLite::SQLite3
  Threads::Threads)

# The bus types, generated as the main build generates them (idl/CMakeLists.txt).
set(GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(GEN_FILES ${GEN_DIR}/covernet.h ${GEN_DIR}/covernet.cxx ${GEN_DIR}/covernetPubSubTypes.h
  ${GEN_DIR}/covernetPubSubTypes.cxx)
add_custom_command(
  OUTPUT ${GEN_FILES}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${GEN_DIR}
  COMMAND ${FASTDDSGEN} -replace -cs -d ${GEN_DIR} ${COVERNET_ROOT}/idl/covernet.idl
  DEPENDS ${COVERNET_ROOT}/idl/covernet.idl
  VERBATIM)
add_library(fuzz_bus STATIC ${GEN_FILES} ${COVERNET_ROOT}/common/dds/envelope_conversion.cpp)
target_include_directories(fuzz_bus SYSTEM PUBLIC ${GEN_DIR})
target_link_libraries(fuzz_bus PUBLIC fuzz_core fastrtps fastcdr)

foreach(target scenario points_csv event_log envelope)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${target} PRIVATE fuzz_core)
endforeach()
target_link_libraries(fuzz_envelope PRIVATE fuzz_bus)
