cmake_minimum_required(VERSION 3.25)
project(yardmesh VERSION 0.1.0 LANGUAGES C CXX)

include(GNUInstallDirs)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The static libraries also go into the shared yardmesh::agent a vehicle embeds.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(YARD_WITH_CYCLONEDDS "Build the Eclipse Cyclone DDS transport backend" ON)
option(YARD_WITH_FASTDDS "Build the eProsima Fast DDS transport backend" ON)
option(YARD_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(YARD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(YARD_BUILD_TESTS "Build the Catch2 tests" ON)
option(YARD_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(YARD_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

# Every project target gets the same warnings; vendor code generated later gets none.
add_library(yard_warnings INTERFACE)
target_compile_options(yard_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(YARD_WARNINGS_AS_ERRORS)
  target_compile_options(yard_warnings INTERFACE -Werror)
endif()
if(YARD_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  if(CMAKE_BUILD_TYPE STREQUAL "Debug")
    # -O1, as AddressSanitizer's documentation advises: at -O0 the sanitized simulation tests
    # ran about 4x slower (145 s against 35 s for one of them) and made CI too long.
    add_compile_options(-O1)
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      # GCC 12 with -fsanitize=address at -O1 reports -Wmaybe-uninitialized inside <regex>
      # (included by catch.hpp), where nothing is uninitialized.
      add_compile_options(-Wno-maybe-uninitialized)
    endif()
  endif()
endif()
if(YARD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "YARD_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage feedback for the libraries too, not only for the fuzz targets' own code.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(yaml-cpp REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(Curses REQUIRED)

add_subdirectory(common/core)
add_subdirectory(common/thread_id)
add_subdirectory(common/config)
add_subdirectory(common/transport)
# DDS backends are plugin modules (yard/transport/plugin.hpp): in the build tree and installed
# at LIBDIR/yardmesh. The build id, kept for the life of the build tree, lets a loader refuse a
# module of another build.
set(YARD_PLUGIN_BUILD_DIR ${PROJECT_BINARY_DIR}/lib/yardmesh)
set(YARD_PLUGIN_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/yardmesh)
if(NOT YARD_PLUGIN_BUILD_ID)
  string(RANDOM LENGTH 16 ALPHABET 0123456789abcdef random_id)
  set(YARD_PLUGIN_BUILD_ID "yardmesh-${PROJECT_VERSION}-${random_id}" CACHE INTERNAL "identity of this build tree's plugins")
endif()
if(YARD_WITH_CYCLONEDDS)
  add_subdirectory(common/transport/cyclonedds)
endif()
if(YARD_WITH_FASTDDS)
  add_subdirectory(common/transport/fastdds)
endif()
add_subdirectory(common/transports)
add_subdirectory(common/process)
add_subdirectory(planner)
add_subdirectory(station)
add_subdirectory(agent)
add_subdirectory(yardsim)
add_subdirectory(view)

# find_package(yardmesh) for software that embeds the vehicle agent (deploy/examples/embed).
set(YARD_PACKAGE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/yardmesh)
install(EXPORT yardmesh-targets NAMESPACE yardmesh:: FILE yardmesh-targets.cmake DESTINATION ${YARD_PACKAGE_DIR})
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/yardmesh-config.cmake.in ${PROJECT_BINARY_DIR}/yardmesh-config.cmake
                              INSTALL_DESTINATION ${YARD_PACKAGE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/yardmesh-config-version.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/yardmesh-config.cmake ${PROJECT_BINARY_DIR}/yardmesh-config-version.cmake
        DESTINATION ${YARD_PACKAGE_DIR})
add_subdirectory(deploy/examples/embed)

if(YARD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(YARD_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
