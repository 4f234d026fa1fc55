# libFuzzer harnesses of the readers (SPACETIME_FUZZ: clang with the sanitizers, the preset
# "sanitize"), one executable per harness. Each is also a ctest (label fuzz) that fuzzes for
# SPACETIME_FUZZ_SECONDS from its seeds and fails on what the harness calls a bug: a crash, a
# sanitizer report, an exception other than spacetime::Error, or one input taking over 10 s.
set(SPACETIME_FUZZ_SECONDS 10 CACHE STRING "Seconds each fuzz ctest fuzzes its harness")
add_custom_target(spacetime_fuzzers)

# The seeds of a harness: the shipped and test files matching `patterns` (relative to the source
# tree), copied into one folder, since libFuzzer reads folders; their paths become their names.
function(spacetime_fuzz_seeds harness)
  set(folder ${CMAKE_CURRENT_BINARY_DIR}/seeds/${harness})
  file(REMOVE_RECURSE ${folder})
  file(MAKE_DIRECTORY ${folder})
  list(TRANSFORM ARGN PREPEND ${PROJECT_SOURCE_DIR}/ OUTPUT_VARIABLE patterns)
  file(GLOB_RECURSE files CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR} ${patterns})
  list(FILTER files EXCLUDE REGEX "(^|/)results/")  # results of runs in the source tree
  foreach(file IN LISTS files)
    string(REPLACE "/" "_" name "${file}")
    configure_file(${PROJECT_SOURCE_DIR}/${file} ${folder}/${name} COPYONLY)
  endforeach()
endfunction()

# A harness `source` as the executable `harness`, and its ctest fuzz.NAME. The corpus it grows is
# kept in corpus/<harness> between runs; a crashing input goes to artifacts/<harness>-crash-*.
function(spacetime_fuzzer name source dictionary)
  set(harness spacetime_fuzz_${name})
  add_executable(${harness} ${source})
  target_link_libraries(${harness} PRIVATE spacetime spdlog::spdlog)
  target_include_directories(${harness} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(${harness} PRIVATE -fsanitize=fuzzer)
  target_link_options(${harness} PRIVATE -fsanitize=fuzzer)
  add_dependencies(${harness} spacetime_plugins)  # the setup harness loads them, as the tool does
  add_dependencies(spacetime_fuzzers ${harness})
  set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus/${harness})
  file(MAKE_DIRECTORY ${corpus} ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
  add_test(NAME fuzz.${name}
           COMMAND ${harness} -max_total_time=${SPACETIME_FUZZ_SECONDS} -timeout=10
                   -dict=${CMAKE_CURRENT_SOURCE_DIR}/${dictionary}
                   -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/artifacts/${harness}-
                   ${corpus} ${CMAKE_CURRENT_BINARY_DIR}/seeds/${harness})
  # Reading the seeds comes on top of the budget.
  math(EXPR timeout "2 * ${SPACETIME_FUZZ_SECONDS} + 60")
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz TIMEOUT ${timeout})
endfunction()

spacetime_fuzzer(setup SetupReaderFuzzer.cpp xml.dict)
spacetime_fuzz_seeds(spacetime_fuzz_setup Setups/*.xml Tests/*.xml)
spacetime_fuzzer(osim OsimReaderFuzzer.cpp xml.dict)
spacetime_fuzz_seeds(spacetime_fuzz_osim Models/*.osim Tests/*.osim)
spacetime_fuzzer(urdf UrdfReaderFuzzer.cpp xml.dict)
spacetime_fuzz_seeds(spacetime_fuzz_urdf Models/*.urdf Tests/*.urdf)
spacetime_fuzzer(sto StoReaderFuzzer.cpp sto.dict)
spacetime_fuzz_seeds(spacetime_fuzz_sto Tests/*.sto Tests/*.mot)
