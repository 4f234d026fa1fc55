# spacetime-benchmark: solves setups once per (parameterization, mesh size) and prints one table
# row per solve (sizes, iterations, status, objective, solve time). A program to run by hand,
# not a ctest: timings depend on the machine. See Tests/Benchmarks/RESULTS.md.
add_executable(spacetime-benchmark spacetime_benchmark.cpp)
# It builds the parameterizations itself (the built-in plugin library, linked as the tests do);
# everything else in a setup comes through the Registry, which also dlopens that library.
target_link_libraries(spacetime-benchmark PRIVATE spacetime spacetime_plugins CLI11::CLI11 spdlog::spdlog)
target_include_directories(spacetime-benchmark PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(spacetime-benchmark PRIVATE SPACETIME_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Not a timing: --perturb-guess solves each row from perturbed guesses (block_move's entries are
# below 1, so each moves by up to 5e-7; the line of seed 3 must show it) and replays every solve;
# the summary line says how many succeeded and replayed (block_move: milliseconds per solve).
add_test(NAME benchmark_perturbed_guesses
  COMMAND spacetime-benchmark --setup block_move --meshes 10 --solvers ipopt --repeat 3 --perturb-guess 1e-6)
set_tests_properties(benchmark_perturbed_guesses PROPERTIES
  PASS_REGULAR_EXPRESSION "seed 3, largest move [1-9][.0-9]*e-0[67]\\).*3 of 3 succeeded and replayed; iterations"
  LABELS benchmark TIMEOUT 120)

# luxo_jump under a user's edits: jump distances 0.2-0.6 m times flights of 0.3-0.5 s, the heavy
# base and a heavy head, each from the generated guess with the shipped setup's everything else;
# it prints the table and fails below 16 of the 17 solved and verified. Two variants at a time, on
# the two processors it asks ctest for.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME variants.luxo_jump
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/luxo_variants.py ${PROJECT_BINARY_DIR} --require=16 --jobs=2)
  set_tests_properties(variants.luxo_jump PROPERTIES LABELS variants TIMEOUT 1500 PROCESSORS 2)
endif()
