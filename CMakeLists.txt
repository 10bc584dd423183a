cmake_minimum_required(VERSION 3.18)
project(cgtoolchain VERSION 1.0.0 LANGUAGES C CXX)

# Release unless the user asks otherwise: the generator and engine are used for real work.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(CG_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(CG_BUILD_TESTS "Build the test suite" ON)
option(CG_BUILD_ENGINE "Build the engine (needs OpenGL, GLUT, GLEW, EGL, OSMesa)" ON)
option(CG_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; see scripts/fuzz.sh)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(CG_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(glm QUIET)
add_library(cg_glm INTERFACE)
target_compile_definitions(cg_glm INTERFACE GLM_FORCE_SILENT_WARNINGS GLM_ENABLE_EXPERIMENTAL)

configure_file(common/version.hpp.in ${CMAKE_BINARY_DIR}/generated/cg/version.hpp @ONLY)

add_subdirectory(common)
add_subdirectory(generator)
if(CG_BUILD_ENGINE)
  add_subdirectory(engine)
endif()
if(CG_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
add_subdirectory(bench)
add_subdirectory(examples)
if(CG_FUZZ)
  add_subdirectory(fuzz)
endif()
