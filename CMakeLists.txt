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

# --- The instruction set: the build machine's x86-64 level, the same results at every level. --
# navbed is built for the highest x86-64 level (v3: AVX2, BMI2; v2: SSE4.2, POPCNT) that the
# build machine's /proc/cpuinfo reports and the compiler accepts, 4-9 % faster than the
# baseline (docs/results.md) with the same run hashes: fused multiply-adds are never used
# (-mno-fma: Eigen issues them as intrinsics whatever the contraction setting, and they round
# once where a multiply and an add round twice; -ffp-contract=off: Clang would contract), no
# floating-point sum is reordered (no -ffast-math), and -fno-math-errno changes no value. A
# binary to copy to older machines: -DNAVBED_X86_LEVEL=baseline.
set(NAVBED_X86_LEVEL auto CACHE STRING "x86-64 level to build for: auto (the build machine's), v3, v2 or baseline")
set_property(CACHE NAVBED_X86_LEVEL PROPERTY STRINGS auto v3 v2 baseline)
include(CheckCXXCompilerFlag)
set(navbed_level ${NAVBED_X86_LEVEL})
if(NOT CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$" OR CMAKE_CROSSCOMPILING)
  set(navbed_level baseline)
elseif(navbed_level STREQUAL "auto")
  set(navbed_level baseline)
  if(EXISTS /proc/cpuinfo)
    file(STRINGS /proc/cpuinfo navbed_cpu_flags REGEX "^flags" LIMIT_COUNT 1)
    set(navbed_v2_flags cx16 lahf_lm popcnt sse4_1 sse4_2 ssse3)
    # (v3's LZCNT, 'abm', is left out: some hypervisors hide it; then -mno-lzcnt below.)
    set(navbed_v3_flags ${navbed_v2_flags} avx avx2 bmi1 bmi2 f16c movbe xsave)
    foreach(level v2 v3)
      set(navbed_has_all ON)
      foreach(flag ${navbed_${level}_flags})
        if(NOT navbed_cpu_flags MATCHES " ${flag}( |$)")
          set(navbed_has_all OFF)
        endif()
      endforeach()
      if(navbed_has_all)
        set(navbed_level ${level})
      endif()
    endforeach()
    if(NOT navbed_cpu_flags MATCHES " abm( |$)")
      set(navbed_no_lzcnt -mno-lzcnt)
    endif()
  endif()
elseif(NOT navbed_level MATCHES "^(v3|v2|baseline)$")
  message(FATAL_ERROR "NAVBED_X86_LEVEL=${NAVBED_X86_LEVEL}: must be auto, v3, v2 or baseline")
endif()
if(NOT navbed_level STREQUAL "baseline")
  check_cxx_compiler_flag(-march=x86-64-${navbed_level} NAVBED_HAS_MARCH_${navbed_level})
  if(NOT NAVBED_HAS_MARCH_${navbed_level})
    set(navbed_level baseline)
  endif()
endif()
message(STATUS "navbed: built for x86-64 level ${navbed_level} ${navbed_no_lzcnt} (NAVBED_X86_LEVEL=${NAVBED_X86_LEVEL})")
add_library(navbed_isa INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  # (-fno-math-errno also lets the distance field's square roots vectorise. The libraries are
  # position-independent for the Python module; -fno-semantic-interposition lets a function be
  # inlined into its own file's callers there too: navbed never interposes its symbols.)
  target_compile_options(navbed_isa INTERFACE -ffp-contract=off -fno-math-errno
                         -fno-semantic-interposition)
  if(NOT navbed_level STREQUAL "baseline")
    target_compile_options(navbed_isa INTERFACE -march=x86-64-${navbed_level} -mno-fma
                           ${navbed_no_lzcnt})
  endif()
endif()
target_link_libraries(navbed_options INTERFACE navbed_isa)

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
