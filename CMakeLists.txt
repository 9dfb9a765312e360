cmake_minimum_required(VERSION 3.25)
# RelWithDebInfo (the default build type) with line tables only, -g1 instead
# of CMake's -g: backtraces keep function names, files and lines, and a build
# from scratch compiles ~30 % faster (one file measured: 20.6 s -> 14.2 s).
# Set before project(), so a -DCMAKE_CXX_FLAGS_RELWITHDEBINFO=... of the user's
# wins; Debug keeps the full debug information.
if(NOT DEFINED CACHE{CMAKE_CXX_FLAGS_RELWITHDEBINFO})
  set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g1 -DNDEBUG" CACHE STRING "Flags of RelWithDebInfo builds")
endif()
project(covernet VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(COVERNET_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# Off by default so that a user's build with another build type or compiler
# never fails on a new warning; `make test` (what CI runs) turns it on.
option(COVERNET_WERROR "Treat warnings in covernet's own code as errors" OFF)
option(COVERNET_BENCHMARKS "Build the benchmark binary" ON)

# Every executable (front door, agent processes, test helpers, bench) lands in build/bin.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

find_package(fastcdr REQUIRED)
find_package(fastrtps 2.9 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(spdlog REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(OpenSSL 3.0 REQUIRED COMPONENTS Crypto)  # key material (common/security), the clock MACs (common/dds)
find_package(Threads REQUIRED)
# Debian builds cpp-httplib as a shared library; its pkg-config file carries
# the feature defines the library was built with (they change its ABI).
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
find_package(GTest REQUIRED)
if(COVERNET_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

include(cmake/CovernetTarget.cmake)

enable_testing()

add_subdirectory(idl)
add_subdirectory(common)
add_subdirectory(agents)
add_subdirectory(gateway)
add_subdirectory(ground_station)
add_subdirectory(deploy)
add_subdirectory(tests)
