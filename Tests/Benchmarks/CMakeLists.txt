# spacetime-benchmark: solves setups once per (parameterization, mesh size) and prints one table
# row per solve (sizes, iterations, status, objective, solve time). A program to run by hand,
# not a ctest: timings depend on the machine. See Tests/Benchmarks/RESULTS.md.
add_executable(spacetime-benchmark spacetime_benchmark.cpp)
# It builds the parameterizations itself (the built-in plugin library, linked as the tests do);
# everything else in a setup comes through the Registry, which also dlopens that library.
target_link_libraries(spacetime-benchmark PRIVATE spacetime spacetime_plugins CLI11::CLI11 spdlog::spdlog)
target_include_directories(spacetime-benchmark PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(spacetime-benchmark PRIVATE SPACETIME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
