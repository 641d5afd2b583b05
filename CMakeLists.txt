cmake_minimum_required(VERSION 3.25)
project(trampoline_validate VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(TRAMP_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TRAMP_WITH_BULLET "Build the Bullet reference engine" ON)

# Warnings on for our code. -fno-math-errno lets sqrt vectorise while results stay IEEE-exact
# (no -ffast-math: reproducible runs matter more than the last percent).
add_library(tramp_options INTERFACE)
target_compile_options(tramp_options INTERFACE -Wall -Wextra -Wpedantic -fno-math-errno)
target_include_directories(tramp_options INTERFACE ${PROJECT_SOURCE_DIR})

find_package(Eigen3 3.3 REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(Threads REQUIRED)
if(TRAMP_WITH_BULLET)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
endif()

add_subdirectory(model)
if(TRAMP_WITH_BULLET)
  add_subdirectory(reference)
endif()
add_subdirectory(suite)
add_subdirectory(reports)
add_subdirectory(app)

if(TRAMP_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
