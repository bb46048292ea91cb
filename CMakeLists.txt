# Planar Sections — top-level build: the C++ core (native/), its GoogleTest tests and the pybind11
# module that the Blender add-on (addon/planar_sections/) imports.
cmake_minimum_required(VERSION 3.18)
project(planar_sections VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

option(PS_BUILD_TESTS "Build the GoogleTest tests of the core" ON)
option(PS_BUILD_PYTHON "Build the pybind11 module for the add-on" ON)

enable_testing()
add_subdirectory(native)
