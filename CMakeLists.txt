cmake_minimum_required(VERSION 3.20)
project(Coons VERSION 0.1.0 LANGUAGES CXX C)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(COONS_TESTS "Build the GoogleTest suites" ON)
option(COONS_BENCH "Build the Google Benchmark programs" OFF)
option(COONS_STRICT "Treat warnings as errors" OFF)
option(COONS_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(COONS_CROSSCHECK "Build the OpenCASCADE cross-check tests" OFF)

# --- Dependencies: Debian packages only (see Makefile for the package list).
find_package(glm REQUIRED)
find_package(CGAL REQUIRED)
find_package(TBB REQUIRED)
# The libraries CGAL's number types link, named as targets in coons_csg's installed link
# interface (CoonsConfig.cmake finds them the same way).
find_package(PkgConfig REQUIRED)
pkg_check_modules(GMP REQUIRED IMPORTED_TARGET gmp)
pkg_check_modules(MPFR REQUIRED IMPORTED_TARGET mpfr)
# Clipper 6.4.2 (2D booleans and offsets, coons_csg's .cpp files only).
pkg_check_modules(POLYCLIPPING REQUIRED IMPORTED_TARGET polyclipping)
find_package(PNG REQUIRED)
# 3MF import/export (coons_io's .cpp files only).
pkg_check_modules(LIB3MF REQUIRED IMPORTED_TARGET lib3MF)
# SVG import (coons_io's .cpp files only): libxml2 reads the XML, Clipper strokes open paths.
pkg_check_modules(LIBXML2 REQUIRED IMPORTED_TARGET libxml-2.0)
find_package(CLI11 REQUIRED)

# Flags shared by every Coons target.
add_library(coons_options INTERFACE)
target_compile_options(coons_options INTERFACE -Wall -Wextra -Wpedantic)
# GCC 12 reports false -Wrestrict positives inside std::string concatenation at -O2
# (GCC bug 105329); they would make COONS_STRICT unusable.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(coons_options INTERFACE -Wno-restrict)
endif()
if(COONS_STRICT)
  target_compile_options(coons_options INTERFACE -Werror)
endif()
if(COONS_SANITIZE)
  # Every finding is fatal (no recovery), so a test under the sanitizers fails on the first.
  target_compile_options(coons_options INTERFACE -fsanitize=address,undefined
    -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(coons_options INTERFACE -fsanitize=address,undefined)
endif()

include(cmake/CoonsModule.cmake)

add_subdirectory(kernel)
add_subdirectory(curves)
add_subdirectory(surfaces)
add_subdirectory(tessellate)
add_subdirectory(csg)
add_subdirectory(render)
add_subdirectory(io)
add_subdirectory(apps/coons)
add_subdirectory(examples)

if(COONS_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(COONS_BENCH)
  add_subdirectory(bench)
endif()

# --- Install and package config so that find_package(Coons [COMPONENTS ...]) works. Each
# module installs its own export set (cmake/CoonsModule.cmake); the config loads the asked
# components and finds the packages their link interfaces name, no more.
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/CoonsConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/CoonsConfig.cmake INSTALL_DESTINATION lib/cmake/Coons)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/CoonsConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/CoonsConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/CoonsConfigVersion.cmake DESTINATION lib/cmake/Coons)
