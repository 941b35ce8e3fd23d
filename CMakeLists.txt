cmake_minimum_required(VERSION 3.20)
project(cbm VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(CBM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# A compiler cache where there is one (scripts/install-deps.sh installs ccache): a rebuild of the same
# sources (the CI's clean clone on a machine that built them before, a second worktree) compiles
# nothing twice. CBM_CCACHE=OFF, or CCACHE_DISABLE=1 in the environment, measures a cold build.
option(CBM_CCACHE "Compile through ccache when it is installed" ON)
if(CBM_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  find_program(CBM_CCACHE_PROGRAM ccache)
  if(CBM_CCACHE_PROGRAM)
    set(CMAKE_CXX_COMPILER_LAUNCHER ${CBM_CCACHE_PROGRAM})
  endif()
endif()
option(CBM_BUILD_TESTS "Build the GoogleTest suites" ON)
# The Python module (python/, `make python`): Debian's interpreter by default, whatever python3 comes
# first on PATH. Off in sanitizer builds (an instrumented module cannot be loaded by the interpreter).
set(CBM_PYTHON_DEFAULT ON)
if(CBM_SANITIZE)
  set(CBM_PYTHON_DEFAULT OFF)
endif()
option(CBM_WITH_PYTHON "Build the Python module (pybind11)" ${CBM_PYTHON_DEFAULT})
set(CBM_PYTHON /usr/bin/python3 CACHE FILEPATH "Python interpreter the module is built for")
if(CBM_WITH_PYTHON)
  # The static libraries go into the module (a shared object).
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

# Warnings for project code only; third-party headers come in as SYSTEM includes.
add_library(cbm_warnings INTERFACE)
target_compile_options(cbm_warnings INTERFACE -Wall -Wextra)
if(CBM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(CHOLMOD REQUIRED)
find_package(Threads REQUIRED)
# Monte-Carlo studies (libmc): SQLite for the sample database; MPI optional (threads without it).
find_package(SQLite3 REQUIRED)
option(CBM_WITH_MPI "Build the Monte-Carlo driver with MPI when MPI is found" ON)
set(CBM_MC_WITH_MPI OFF)
if(CBM_WITH_MPI)
  find_package(MPI COMPONENTS CXX QUIET)
  if(MPI_CXX_FOUND)
    set(CBM_MC_WITH_MPI ON)
  endif()
endif()
message(STATUS "cbm mc: MPI ${CBM_MC_WITH_MPI}")

# Each stage can be switched off while it is being worked on (all ON for `make test`).
option(CBM_WITH_CBM "Build libcbm (layup preprocessor)" ON)
option(CBM_WITH_DYN "Build libdyn (rotating-beam dynamics)" ON)

# The layers, bottom up (README "What is here"): core <- beam <- cbm (sections); core <- aero;
# beam + aero <- dyn; cbm + dyn <- rotor <- mc <- cli, python.
add_subdirectory(libcore)
add_subdirectory(libbeam)
add_subdirectory(libaero)
if(CBM_WITH_DYN)
  add_subdirectory(libdyn)
endif()
if(CBM_WITH_CBM)
  add_subdirectory(libcbm)
endif()
if(CBM_WITH_CBM AND CBM_WITH_DYN)
  add_subdirectory(librotor)
  add_subdirectory(libmc)
  add_subdirectory(cli)
endif()
# Benchmarks measure the release build; an instrumented build would only time the sanitizers (and
# its CI pass is the longest part of .ci/run).
if(NOT CBM_SANITIZE)
  add_subdirectory(bench)
endif()

if(CBM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(CBM_WITH_PYTHON AND CBM_WITH_CBM AND CBM_WITH_DYN)
  add_subdirectory(python)
endif()
include(cmake/cbmInstall.cmake)
