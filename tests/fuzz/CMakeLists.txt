# libFuzzer targets for the input readers (docs/tables.md case tables). A project of its own, built by
# tests/fuzz/run with clang++ into build/fuzz; it is deliberately not part of the main build
# (tests/CMakeLists.txt does not add it): libFuzzer needs clang, and the main build uses g++.
#
# The sources under test are compiled here directly, instrumented for coverage and for
# AddressSanitizer + UndefinedBehaviorSanitizer; nothing here depends on Bullet or the CLI.
cmake_minimum_required(VERSION 3.25)
project(tramp_fuzz LANGUAGES CXX)

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "libFuzzer needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

get_filename_component(TRAMP_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)

find_package(Eigen3 3.3 REQUIRED CONFIG)

# -fno-sanitize-recover=all: every UBSan report aborts, so libFuzzer records it as a crash.
# The floating-point flags are the main build's (top-level CMakeLists.txt), so the code under test
# behaves the same; no -march, so the fuzzers run on any x86-64 (-Wno-psabi: the model's 4-lane
# vector helpers then warn that their ABI differs without AVX, which is harmless for internal code).
set(TRAMP_FUZZ_SANITIZERS address,undefined)
add_library(tramp_fuzz_options INTERFACE)
target_compile_options(tramp_fuzz_options INTERFACE
  -g -fno-omit-frame-pointer -fno-sanitize-recover=all -Wno-psabi
  -fno-math-errno -fno-trapping-math -ffp-contract=off)
target_include_directories(tramp_fuzz_options INTERFACE "${TRAMP_ROOT}")
target_link_libraries(tramp_fuzz_options INTERFACE Eigen3::Eigen)

# The code under test: coverage-instrumented (fuzzer-no-link), without libFuzzer's main.
file(GLOB TRAMP_MODEL_SOURCES CONFIGURE_DEPENDS "${TRAMP_ROOT}/core/*.cpp" "${TRAMP_ROOT}/model/*.cpp"
  "${TRAMP_ROOT}/model/integrators/*.cpp")
add_library(tramp_fuzz_core STATIC
  "${TRAMP_ROOT}/tables/csv.cpp"
  "${TRAMP_ROOT}/tables/case_table.cpp"
  "${TRAMP_ROOT}/tables/names.cpp"
  "${TRAMP_ROOT}/tables/output_paths.cpp"
  "${TRAMP_ROOT}/tables/check_status.cpp"
  "${TRAMP_ROOT}/tables/check_table.cpp"
  "${TRAMP_ROOT}/tables/check_tally.cpp"
  "${TRAMP_ROOT}/validation/checks.cpp"
  "${TRAMP_ROOT}/runs/metrics.cpp"
  "${TRAMP_ROOT}/validation/selection.cpp"
  "${TRAMP_ROOT}/tables/table_reader.cpp"
  "${TRAMP_ROOT}/tables/failure_table.cpp"
  "${TRAMP_ROOT}/tables/stability_map_table.cpp"
  ${TRAMP_MODEL_SOURCES})
target_compile_options(tramp_fuzz_core PRIVATE -fsanitize=fuzzer-no-link,${TRAMP_FUZZ_SANITIZERS})
target_link_libraries(tramp_fuzz_core PUBLIC tramp_fuzz_options)

foreach(target fuzz_csv fuzz_cases fuzz_outputs)
  add_executable(${target} ${target}.cpp)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer,${TRAMP_FUZZ_SANITIZERS} -Wall -Wextra)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,${TRAMP_FUZZ_SANITIZERS})
  target_link_libraries(${target} PRIVATE tramp_fuzz_core)
endforeach()
