cmake_minimum_required(VERSION 3.22)
project(formation_strategy VERSION 0.1.0 LANGUAGES CXX)

# A RoboCup Soccer Simulation 2D team whose positioning is learned (see README.md, docs/ARCHITECTURE.md).

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FS_BUILD_TESTS "Build the unit tests and regression matches" ON)
option(FS_BUILD_BENCH "Build the Google Benchmark programs in bench/" ON)
option(FS_BUILD_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(FS_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

include(cmake/FsCompile.cmake)

find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
find_package(OpenCVModules REQUIRED)   # opencv::core, opencv::imgproc, opencv::imgcodecs, opencv::highgui
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(ZLIB REQUIRED)

# Header-only vocabulary shared by every module (Vector2D, Result, FS_DEMAND).
add_library(fs_common INTERFACE)
target_include_directories(fs_common INTERFACE ${PROJECT_SOURCE_DIR}/include)
target_compile_features(fs_common INTERFACE cxx_std_20)

# One library per concern; dependencies point one way: rcss -> world -> agent; sim uses rcss;
# learn, assign and context depend on none of ours but common.
foreach(module rcss sim server world learn context assign agent coach scenario stats viz edit eval)
  if(EXISTS ${PROJECT_SOURCE_DIR}/src/${module}/CMakeLists.txt)
    add_subdirectory(src/${module})
  endif()
endforeach()
add_subdirectory(src/apps)

# `cmake --install` / `colcon build`: the binaries, the team scripts and the shipped formations.
install(DIRECTORY formations/ DESTINATION share/${PROJECT_NAME}/formations)
install(PROGRAMS tools/start.sh tools/match.sh DESTINATION share/${PROJECT_NAME}/tools)

if(FS_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  include(cmake/FsTesting.cmake)
  add_subdirectory(tests)
endif()

if(FS_BUILD_BENCH AND NOT FS_SANITIZE)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: bench/ skipped")
  endif()
endif()

if(FS_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
