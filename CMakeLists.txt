cmake_minimum_required(VERSION 3.20)
project(harmonav VERSION 0.1.0 DESCRIPTION "Vision-based robot navigation with harmony-search-designed stable adaptive fuzzy controllers" LANGUAGES C CXX)

# Options. Under scikit-build-core every option is set explicitly in pyproject.toml
# (an option defaulting to ${SKBUILD} would be cached OFF).
option(HARMONAV_BUILD_TESTS "Build the GoogleTest suites and register every suite with ctest" ${PROJECT_IS_TOP_LEVEL})
option(HARMONAV_BUILD_APPS "Build the command-line and on-robot executables" ON)
option(HARMONAV_BUILD_PYTHON "Build the pybind11 extension harmonav._core" OFF)
option(HARMONAV_BUILD_BENCH "Build the C++ benchmarks in bench/" OFF)
option(HARMONAV_BUILD_FIRMWARE_TESTS "Register the firmware's host, fuzz and gpsim tests with ctest" ${HARMONAV_BUILD_TESTS})
option(HARMONAV_SANITIZE "AddressSanitizer and UndefinedBehaviorSanitizer, and with clang the readers' fuzz target (tools/run-sanitizers)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_program(HARMONAV_CCACHE ccache)
if(HARMONAV_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${HARMONAV_CCACHE})
  set(CMAKE_C_COMPILER_LAUNCHER ${HARMONAV_CCACHE})
endif()

if(HARMONAV_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_compile_options(-fsanitize=fuzzer-no-link)  # coverage for the fuzz target
  endif()
endif()

# Dependencies, each with the Debian 12 package that provides it: every missing
# one is named in a single error (tools/bootstrap installs them all).
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
set(HARMONAV_MISSING_PACKAGES)
find_package(Eigen3 3.3 QUIET NO_MODULE)
if(NOT Eigen3_FOUND)
  list(APPEND HARMONAV_MISSING_PACKAGES libeigen3-dev)
endif()
find_package(nlohmann_json 3.2 QUIET)
if(NOT nlohmann_json_FOUND)
  list(APPEND HARMONAV_MISSING_PACKAGES nlohmann-json3-dev)
endif()
# The core library and the Python extension need OpenCV core and imgproc only;
# the robot's camera and image-folder sources (harmonav::platform) also imgcodecs and videoio.
set(HARMONAV_OPENCV_MODULES core imgproc)
if(HARMONAV_BUILD_APPS OR HARMONAV_BUILD_TESTS)
  list(APPEND HARMONAV_OPENCV_MODULES imgcodecs videoio)
endif()
find_package(OpenCVModules QUIET COMPONENTS ${HARMONAV_OPENCV_MODULES})
if(HARMONAV_BUILD_APPS)
  find_package(CLI11 2.1 CONFIG QUIET)  # harmonav-navigate's command line
  if(NOT CLI11_FOUND)
    list(APPEND HARMONAV_MISSING_PACKAGES libcli11-dev)
  endif()
endif()
foreach(module IN LISTS OpenCVModules_MISSING)
  list(APPEND HARMONAV_MISSING_PACKAGES libopencv-${module}-dev)
endforeach()
if(HARMONAV_BUILD_TESTS)
  find_package(GTest QUIET)
  if(NOT GTest_FOUND)
    list(APPEND HARMONAV_MISSING_PACKAGES libgtest-dev)
  endif()
  find_package(PkgConfig QUIET)
  if(PkgConfig_FOUND)
    pkg_check_modules(HARMONAV_FUZZYLITE QUIET fuzzylite)
  endif()
  if(NOT PkgConfig_FOUND)
    list(APPEND HARMONAV_MISSING_PACKAGES pkg-config)
  elseif(NOT HARMONAV_FUZZYLITE_FOUND)
    list(APPEND HARMONAV_MISSING_PACKAGES libfuzzylite-dev)
  endif()
  find_program(HARMONAV_CLANG_FORMAT NAMES clang-format clang-format-14)
  if(NOT HARMONAV_CLANG_FORMAT)
    list(APPEND HARMONAV_MISSING_PACKAGES clang-format)
  endif()
endif()
if(HARMONAV_MISSING_PACKAGES)
  list(JOIN HARMONAV_MISSING_PACKAGES " " _packages)
  message(FATAL_ERROR "harmonav: missing dependencies. On Debian 12 install them with\n"
                      "  sudo apt-get install ${_packages}\n"
                      "(tools/bootstrap installs every package the build and the tests need; README.md lists them).")
endif()
find_package(Threads REQUIRED)

include(GNUInstallDirs)

# ---------------------------------------------------------------- the core library
add_library(harmonav_core STATIC)
add_library(harmonav::core ALIAS harmonav_core)
target_include_directories(harmonav_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/cpp/include>
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/firmware/protocol>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(harmonav_core
  # nlohmann_json is public: harmonav/json.hpp, the one JSON reader, includes it
  PUBLIC Eigen3::Eigen OpenCV::core OpenCV::imgproc Threads::Threads nlohmann_json::nlohmann_json)
set(HARMONAV_WARNINGS
  $<$<AND:$<COMPILE_LANGUAGE:CXX>,$<CXX_COMPILER_ID:GNU,Clang>>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion>
  # GCC 12 reports Eigen storage inside std::optional as maybe-uninitialized (a known false positive)
  $<$<AND:$<COMPILE_LANGUAGE:CXX>,$<CXX_COMPILER_ID:GNU>>:-Wno-maybe-uninitialized>)
target_compile_options(harmonav_core PRIVATE ${HARMONAV_WARNINGS})
target_compile_definitions(harmonav_core PUBLIC HARMONAV_VERSION="${PROJECT_VERSION}")

# Each namespace lists its own sources.
add_subdirectory(cpp/src)

if(HARMONAV_BUILD_APPS)
  add_subdirectory(cpp/apps)
endif()

if(HARMONAV_BUILD_PYTHON)
  add_subdirectory(python/bindings)
endif()

if(HARMONAV_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  if(HARMONAV_BUILD_FIRMWARE_TESTS AND EXISTS ${PROJECT_SOURCE_DIR}/firmware/CMakeLists.txt)
    add_subdirectory(firmware)
  endif()
endif()

if(HARMONAV_SANITIZE AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_subdirectory(tests/fuzz)
endif()

if(HARMONAV_BUILD_BENCH)
  add_subdirectory(bench)
endif()
