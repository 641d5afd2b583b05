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
option(TRAMP_WITH_MUJOCO "Build the MuJoCo engine" ON)

set(TRAMP_ARCH "x86-64-v3" CACHE STRING "-march level for our code (x86-64-v3: AVX2; empty: compiler default)")

# Warnings on for our code. The floating-point flags keep every result IEEE-exact and
# reproducible while letting the hot loops vectorise: -fno-math-errno (sqrt needs no errno),
# -fno-trapping-math (we never trap on FP exceptions, so a guarded division may be computed
# unconditionally), -ffp-contract=off (no FMA contraction: the same bits with or without FMA
# hardware). No -ffast-math: it would reorder sums and change results.
add_library(tramp_options INTERFACE)
target_compile_options(tramp_options INTERFACE -Wall -Wextra -Wpedantic
  -fno-math-errno -fno-trapping-math -ffp-contract=off)
if(TRAMP_ARCH)
  target_compile_options(tramp_options INTERFACE -march=${TRAMP_ARCH})
endif()
target_include_directories(tramp_options INTERFACE ${PROJECT_SOURCE_DIR})

find_package(Eigen3 3.3 REQUIRED CONFIG)
find_package(CLI11 REQUIRED CONFIG)
find_package(Threads REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)   # part of GCC: one large net on both cores
if(TRAMP_WITH_BULLET)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)
endif()
if(TRAMP_WITH_MUJOCO)
  find_package(mujoco REQUIRED CONFIG)   # Debian libmujoco-dev 2.2.2: target mujoco::mujoco
  # Debian's mujocoTargets.cmake also lists /usr/include/libqhull_r/, a build-time dependency of
  # MuJoCo that none of its public headers includes; CMake refuses a target with a missing
  # include folder, so keep only the folders that exist (no need to install libqhull-dev).
  get_target_property(_mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
  set(_mujoco_existing "")
  foreach(_dir IN LISTS _mujoco_includes)
    if(EXISTS "${_dir}")
      list(APPEND _mujoco_existing "${_dir}")
    endif()
  endforeach()
  set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_mujoco_existing}")
endif()

add_subdirectory(core)
add_subdirectory(model)
add_subdirectory(exact)
add_subdirectory(modal)
if(TRAMP_WITH_BULLET)
  add_subdirectory(reference)
endif()
if(TRAMP_WITH_MUJOCO)
  add_subdirectory(mujoco)
endif()
add_subdirectory(tables)
add_subdirectory(runs)
add_subdirectory(truth)
add_subdirectory(validation)
add_subdirectory(studies)
add_subdirectory(reports)
add_subdirectory(app)

if(TRAMP_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
