# Forward-dynamics verification runs (label `verification`): every setup in Setups/ (globbed at
# configure time) solved into a temporary folder and replayed by the ForwardDynamicsVerifier, then
# its solution.sto checked again by `spacetime-tool verify`; each prints a one-line figure (max
# |q error|, passed). And corrupted solutions, which must fail `verify` naming the coordinate
# that diverged first and when (CorruptedSolutionTest.cpp).
file(GLOB SPACETIME_VERIFIED_SETUPS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/Setups/*.xml)
list(SORT SPACETIME_VERIFIED_SETUPS)
# Each keeps its results in SOLVED_SETUPS/NAME: the fixture solved_setups, which the corrupted-
# solution tests and the OpenSim cross-check read instead of solving every setup again.
set(SPACETIME_SOLVED_SETUPS ${CMAKE_BINARY_DIR}/verification CACHE INTERNAL "")
foreach(setup IN LISTS SPACETIME_VERIFIED_SETUPS)
  get_filename_component(setup_name "${setup}" NAME_WE)
  add_test(NAME verification.${setup_name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/verify_setup.sh $<TARGET_FILE:spacetime-tool> ${setup}
                   ${SPACETIME_SOLVED_SETUPS}/${setup_name})
  set_tests_properties(verification.${setup_name} PROPERTIES LABELS verification TIMEOUT 600
                       FIXTURES_SETUP solved_setups)
endforeach()

add_executable(spacetime_verification_tests CorruptedSolutionTest.cpp)
target_link_libraries(spacetime_verification_tests PRIVATE spacetime nlohmann_json::nlohmann_json GTest::gtest_main)
target_include_directories(spacetime_verification_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(spacetime_verification_tests PRIVATE
  SPACETIME_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SPACETIME_TOOL_PATH="$<TARGET_FILE:spacetime-tool>")
add_dependencies(spacetime_verification_tests spacetime-tool spacetime_plugins)
gtest_discover_tests(spacetime_verification_tests WORKING_DIRECTORY ${CMAKE_BINARY_DIR} DISCOVERY_TIMEOUT 60
                     PROPERTIES LABELS verification FIXTURES_REQUIRED solved_setups
                                ENVIRONMENT SPACETIME_SOLVED_SETUPS=${SPACETIME_SOLVED_SETUPS})
