cmake_minimum_required(VERSION 3.25)
project(ferro VERSION 0.1.0 LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL CMAKE_BINARY_DIR)
  message(FATAL_ERROR "In-source builds are refused: use cmake -B build (or a preset).")
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FERRO_WERROR "Treat warnings as errors" OFF)
option(FERRO_SANITIZE "Build with ASan/UBSan; any report aborts (scripts/run-sanitizers)" OFF)
option(FERRO_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; scripts/fuzz)" OFF)
option(FERRO_BUILD_TESTS "Build the tests" ON)
option(FERRO_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(FERRO_BUILD_PYTHON "Build the Python module ferro (python/, needs pybind11-dev and python3-dev)" ON)

# The Python module is a shared library over the same static libraries: they must be
# position-independent.
if(FERRO_BUILD_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

include(cmake/FerroWarnings.cmake)

# Dependencies: Debian packages only (scripts/setup.sh installs them).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
find_package(CHOLMOD REQUIRED)
find_package(SUNDIALS REQUIRED)          # CVODE: the vehicle's variable-step integrator
find_package(Spectra REQUIRED)           # eigenvalues of the track (modes)
find_package(Boost 1.74 REQUIRED)        # Boost.Math (elliptic integrals), Boost.Interprocess

add_subdirectory(src)

if(FERRO_FUZZ)
  add_subdirectory(fuzz)
endif()

if(FERRO_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  include(cmake/FerroTesting.cmake)
  add_subdirectory(tests)
endif()
# After enable_testing(): the Python module registers its pytest files with CTest.
if(FERRO_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(FERRO_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(benchmarks)
endif()
