cmake_minimum_required(VERSION 3.25)
project(terrlab VERSION 0.1.0 LANGUAGES CXX C)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Warnings apply to our code only; generated and third-party headers come in as SYSTEM.
set(TERRLAB_WARNINGS -Wall -Wextra -Wpedantic -Wshadow=local -Wnon-virtual-dtor)
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")  # the fuzz preset: clang spells GCC's -Wshadow=local this way
  list(TRANSFORM TERRLAB_WARNINGS REPLACE "^-Wshadow=local$" "-Wshadow-uncaptured-local")
endif()
# OFF for a plain CMake build; ./terrlab (and so CI) turns it on (TERRLAB_WERROR=OFF ./terrlab opts out).
option(TERRLAB_WERROR "Treat warnings as errors" OFF)
if(TERRLAB_WERROR)
  list(APPEND TERRLAB_WARNINGS -Werror)
endif()

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(TerrlabDependencies)
include(TerrlabFastddsgen)
include(TerrlabTarget)

enable_testing()

add_subdirectory(idl)
add_subdirectory(common)
# The libFuzzer targets (tests/fuzz, preset "fuzz", clang): only the libraries they need, nothing else.
option(TERRLAB_FUZZ "Build only the libFuzzer targets of tests/fuzz (clang; CMake preset fuzz)" OFF)
if(TERRLAB_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
# The components (docs/COMPONENTS.md); each joins the build when its folder exists. While components are
# being written side by side, configure a build of only some: -DTERRLAB_COMPONENTS="ins_bridge;terrain_nav".
set(TERRLAB_COMPONENTS "vehicle_sim;sensor_sim;ins_bridge;terrain_nav" CACHE STRING "components to build")
foreach(component ${TERRLAB_COMPONENTS})
  if(EXISTS ${PROJECT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()
add_subdirectory(scenarios/runner)
add_subdirectory(scenarios/examples)
add_subdirectory(tests)
add_subdirectory(bench)
