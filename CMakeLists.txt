cmake_minimum_required(VERSION 3.18)
project(HyGear VERSION 0.1.0 LANGUAGES CXX)

# HyGear: lumped / hybrid dynamics of wind-turbine gearboxes.
# Folder = library; dependencies run one way (see doc/architecture.md):
#   app -> analyses -> {modal, assembly} -> {model, linsolve} -> geometry -> core
#   io (case reader, writers) sits beside analyses and feeds them a Model.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

option(HYGEAR_WERROR "Treat warnings as errors" OFF)
option(HYGEAR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# PETSc (with MPI): the `petsc` linear-solver backend, distributed FE rings and `sweep --mpi`.
# AUTO uses it when pkg-config finds PETSc (scripts/install-deps.sh installs it by default).
set(HYGEAR_WITH_PETSC AUTO CACHE STRING "PETSc/MPI backend: ON, OFF or AUTO (when found)")
set_property(CACHE HYGEAR_WITH_PETSC PROPERTY STRINGS ON OFF AUTO)
option(HYGEAR_BUILD_TESTS "Build the Catch2 test suite" ON)
option(HYGEAR_FUZZ "Build the libFuzzer harness of the case reader (clang++; doc/fuzzing.md)" OFF)
# Unity (jumbo) build: each target's sources compiled 8 to a translation unit, so Eigen's,
# VTK's and Catch2's headers are parsed once per 8 files; 2.6x faster for src/analyses under the
# sanitizers (doc/performance.md, "CI time"). CI's sanitizer pass uses it; the release build
# does not, so that every file keeps compiling on its own.
option(HYGEAR_UNITY "Unity build (CI's sanitizer pass)" OFF)
if(HYGEAR_UNITY)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()

add_compile_options(-Wall -Wextra)
if(HYGEAR_WERROR)
  add_compile_options(-Werror)
endif()
if(HYGEAR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

if(HYGEAR_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "HYGEAR_FUZZ needs clang++ (libFuzzer): configure with CXX=clang++")
  endif()
  # Coverage instrumentation and sanitizers for every library; the harness links libFuzzer.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(SuiteSparse REQUIRED)            # cmake/FindSuiteSparse.cmake
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_path(SPECTRA_INCLUDE_DIR Spectra/SymEigsShiftSolver.h REQUIRED)
find_package(VTK 9 REQUIRED COMPONENTS CommonCore CommonDataModel IOXML)
set(HYGEAR_USE_PETSC OFF)
if(NOT HYGEAR_WITH_PETSC STREQUAL "OFF")
  find_package(PkgConfig)
  if(HYGEAR_WITH_PETSC STREQUAL "AUTO")
    if(PkgConfig_FOUND)
      pkg_check_modules(PETSC IMPORTED_TARGET PETSc)
      pkg_check_modules(SLEPC IMPORTED_TARGET SLEPc)
    endif()
    find_package(MPI COMPONENTS CXX)
    if(PETSC_FOUND AND MPI_CXX_FOUND)
      set(HYGEAR_USE_PETSC ON)
    else()
      message(STATUS "PETSc or MPI not found: building without the petsc backend "
                     "(scripts/install-deps.sh installs them)")
    endif()
  else()
    find_package(PkgConfig REQUIRED)
    pkg_check_modules(PETSC REQUIRED IMPORTED_TARGET PETSc)
    pkg_check_modules(SLEPC IMPORTED_TARGET SLEPc)
    find_package(MPI REQUIRED COMPONENTS CXX)
    set(HYGEAR_USE_PETSC ON)
  endif()
  if(HYGEAR_USE_PETSC)
    message(STATUS "PETSc ${PETSC_VERSION} with MPI ${MPI_CXX_VERSION}: petsc backend on")
  endif()
endif()

add_subdirectory(src)
if(HYGEAR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HYGEAR_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
