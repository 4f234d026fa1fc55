cmake_minimum_required(VERSION 3.22)
project(spacetime VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the solver's speed is a feature.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_VISIBILITY_PRESET default)

# Every shared library (core, built-in plugins, example plugin) in one folder: the core finds
# its built-in plugin library next to itself, in the build tree and in the installed tree.
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

include(GNUInstallDirs)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

find_package(Simbody CONFIG REQUIRED)
find_package(SUNDIALS 6.4 CONFIG REQUIRED COMPONENTS cvodes)
find_package(Eigen3 3.4 CONFIG REQUIRED)
find_package(tinyxml2 CONFIG REQUIRED)
find_package(urdfdom CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(spdlog CONFIG REQUIRED)
find_package(nlohmann_json 3 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
# SuiteSparse's AMD and LDL (libsuitesparse-dev): SparseLdlt, Ipopt's linear solver ldlt. Debian
# 12's SuiteSparse 5.12 installs no CMake package files, so by header and library names.
find_path(SUITESPARSE_INCLUDE_DIR suitesparse/ldl.h REQUIRED)
find_library(SUITESPARSE_AMD_LIBRARY amd REQUIRED)
find_library(SUITESPARSE_LDL_LIBRARY ldl REQUIRED)

option(SPACETIME_BUILD_TESTS "Build the test suite" ON)

# AddressSanitizer (with LeakSanitizer) and UndefinedBehaviorSanitizer on every target: a memory
# error or undefined behaviour then fails the test that reaches it instead of passing by luck.
# The preset "sanitize" (CMakePresets.json) turns it on with clang-14, as ./setup.sh test does.
option(SPACETIME_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(SPACETIME_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# libFuzzer harnesses of the readers (Tests/Fuzz). They need clang and the sanitizers, which turn a
# silent memory error into a crash the fuzzer sees; every target gets libFuzzer's coverage
# instrumentation, so it is guided by the readers' branches, not only the harness's.
option(SPACETIME_FUZZ "Build the libFuzzer harnesses (Tests/Fuzz; clang with SPACETIME_SANITIZE)" OFF)
if(SPACETIME_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR NOT SPACETIME_SANITIZE)
    message(FATAL_ERROR "SPACETIME_FUZZ needs clang (CMAKE_CXX_COMPILER=clang++-14) and SPACETIME_SANITIZE=ON")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Python bindings (Bindings/python): ON when pybind11 and Python's headers are found. Debian's
# /usr/bin/python3 unless Python_EXECUTABLE says otherwise (not a pyenv shim on PATH: stack.md, 4).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3 QUIET COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG QUIET)
if(Python_FOUND AND pybind11_FOUND)
  set(_spacetime_python_default ON)
else()
  set(_spacetime_python_default OFF)
endif()
option(SPACETIME_PYTHON "Build the Python module spacetime (Bindings/python)" ${_spacetime_python_default})

add_subdirectory(Core)
add_subdirectory(Plugins)
add_subdirectory(Plugins/ExamplePlugin)
if(SPACETIME_PYTHON)
  add_subdirectory(Bindings/python)
endif()
if(SPACETIME_BUILD_TESTS)
  enable_testing()
  add_subdirectory(Tests)
  if(SPACETIME_PYTHON)
    add_subdirectory(Tests/Python)  # pytest over the bindings and the report (label python)
  endif()
endif()

include(CMakePackageConfigHelpers)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/spacetimeConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
configure_package_config_file(cmake/spacetimeConfig.cmake.in ${CMAKE_BINARY_DIR}/spacetimeConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/spacetime)
install(FILES ${CMAKE_BINARY_DIR}/spacetimeConfig.cmake ${CMAKE_BINARY_DIR}/spacetimeConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/spacetime)
install(EXPORT spacetimeTargets NAMESPACE spacetime:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/spacetime)
# Setups/results/ holds the results of runs in the source tree (git-ignored): not installed.
install(DIRECTORY Models Setups DESTINATION ${CMAKE_INSTALL_DATADIR}/spacetime
  PATTERN results EXCLUDE)
