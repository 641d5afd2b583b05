# Speed is measured here, never asserted in tests.
find_package(benchmark REQUIRED)
add_executable(force_kernel_benchmark force_kernel_benchmark.cpp)
target_link_libraries(force_kernel_benchmark PRIVATE tramp_validation tramp_studies tramp_model tramp_options benchmark::benchmark)
