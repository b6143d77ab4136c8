cmake_minimum_required(VERSION 3.22)
project(navbed VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Testbed for mobile-robot navigation in changing environments")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(NAVBED_WERROR "Treat compiler warnings as errors" OFF)
option(NAVBED_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(NAVBED_BUILD_TESTS "Build the test suite" ON)
option(NAVBED_BUILD_BENCH "Build the benchmarks in tools/bench" ON)
option(NAVBED_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; preset fuzz)" OFF)
option(NAVBED_PYTHON "Build the Python module (import navbed) when pybind11 is found" ON)

# --- Dependencies: Debian 12 packages only (see README "Dependencies"). ---------------------
find_package(PkgConfig REQUIRED)
# Debian's BulletConfig.cmake has relative paths and names a library it does not ship, so
# Bullet comes through pkg-config. The default 'bullet' module is single precision; never
# define BT_USE_DOUBLE_PRECISION with it (src/sim checks sizeof(btScalar) at compile time).
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)
# OSMesa through pkg-config only: linking -lGL beside it turns every GL call into a no-op. The
# renderer does not link it: it loads the library by its soname when it first renders
# (src/render/renderer.cpp says why), so only the headers and the soname are taken here.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_library(NAVBED_OSMESA_FILE NAMES OSMesa HINTS ${OSMESA_LIBRARY_DIRS} REQUIRED)
execute_process(COMMAND objdump -p ${NAVBED_OSMESA_FILE} OUTPUT_VARIABLE navbed_osmesa_headers
                ERROR_QUIET)
if(navbed_osmesa_headers MATCHES "SONAME +([^ \n]+)")
  set(NAVBED_OSMESA_SONAME ${CMAKE_MATCH_1})
else()  # no objdump: the file itself
  get_filename_component(NAVBED_OSMESA_SONAME ${NAVBED_OSMESA_FILE} REALPATH)
endif()
message(STATUS "navbed: OSMesa is loaded at run time as ${NAVBED_OSMESA_SONAME}")
pkg_check_modules(TINYXML2 REQUIRED IMPORTED_TARGET tinyxml2)  # Gazebo worlds (navbed import)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CLI11 CONFIG REQUIRED)
find_package(yaml-cpp CONFIG REQUIRED)  # 0.7: the target is plain 'yaml-cpp'
find_package(nlohmann_json 3.2 REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)

# The Python module: pybind11 and Debian's /usr/bin/python3 (the PATH's first python3 may be
# another one, without numpy); -DPython_EXECUTABLE=... chooses another. Every library is then
# built position-independent, to link into the module.
if(NAVBED_PYTHON)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(Python 3.9 COMPONENTS Interpreter Development.Module)
  if(Python_FOUND)
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
  if(pybind11_FOUND)
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
    message(STATUS "navbed: Python module for ${Python_EXECUTABLE} (pybind11 ${pybind11_VERSION})")
  else()
    message(STATUS "navbed: no Python module (pybind11-dev or the Python headers missing)")
    set(NAVBED_PYTHON OFF)
  endif()
endif()

# --- Warnings and sanitizers for navbed's own targets. --------------------------------------
add_library(navbed_options INTERFACE)
target_compile_options(navbed_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       $<$<BOOL:${NAVBED_WERROR}>:-Werror>)
# GCC 12 at -O2 reports -Wrestrict on ordinary std::string concatenation (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(navbed_options INTERFACE -Wno-restrict)
endif()
if(NAVBED_SANITIZE)
  target_compile_options(navbed_options INTERFACE -fsanitize=address,undefined
                         -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(navbed_options INTERFACE -fsanitize=address,undefined)
endif()
if(NAVBED_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "NAVBED_FUZZ needs clang (libFuzzer): use the preset 'fuzz'")
  endif()
  target_compile_options(navbed_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                         -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(navbed_options INTERFACE -fsanitize=address,undefined)
endif()

# navbed_module(NAME SOURCES... DEPS targets... [PRIVATE_DEPS targets...]): one library per
# module of docs/design.md. The link graph is the layer graph: a module can only include what
# it links. DEPS are the navbed modules (and libraries) its headers expose; PRIVATE_DEPS the
# third-party libraries only its sources use (Bullet in sim, OSMesa and libpng in render,
# yaml-cpp in map and scenario), so that no other module can include them by accident.
function(navbed_module name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(navbed_${name} STATIC ${ARG_SOURCES})
  target_include_directories(navbed_${name} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(navbed_${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS} navbed_options)
  target_compile_definitions(navbed_${name} PRIVATE
                             NAVBED_VERSION="${PROJECT_VERSION}")
endfunction()

add_subdirectory(src)
if(NAVBED_PYTHON)
  add_subdirectory(python)
endif()
if(NAVBED_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(NAVBED_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(NAVBED_BUILD_BENCH)
  add_subdirectory(tools/bench)
endif()
