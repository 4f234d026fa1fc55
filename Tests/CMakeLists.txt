# The test suite mirrors the source tree: Tests/Core/<Folder>/<Thing>Test.cpp tests Core/<Folder>/<Thing>.
find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE SPACETIME_TEST_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/Core/*Test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/Plugins/*Test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/Setups/*Test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/Support/*.cpp)
# The corrupted-solution tests solve setups end to end: their own executable, labelled
# verification (Core/Verification/CMakeLists.txt).
list(FILTER SPACETIME_TEST_SOURCES EXCLUDE REGEX ".*/Core/Verification/CorruptedSolutionTest\\.cpp$")
# ./setup.sh test runs the unit tests in its sanitizer build; its optimized build then needs only
# the files that hold the tests labelled solve below (too slow under the sanitizers), and OFF
# saves compiling the rest twice. ON (the default) builds every test.
option(SPACETIME_UNIT_TESTS "Build every unit test (OFF: only the test files holding the solve tests)" ON)
set(SPACETIME_SOLVE_TEST_FILES
  Setups/LuxoJumpTest Setups/LuxoJumpMeshTest Setups/LuxoHurdleTest Setups/DoublePendulumConvergenceTest
  Setups/DerivativeCheckTest Setups/UrdfSetupsTest Setups/ParticleSetupsTest Setups/HumanSquatJumpTest Setups/HumanWalkTest Setups/HumanSitToStandTest
  Core/Tool/MeshRefinementTest
  Core/Tool/SpacetimeToolTest Core/Tool/FailureCausesTest Core/Tool/SetupTemplateTest Core/Tool/ToolInterruptionTest
  Plugins/Solvers/LbfgsPenaltySolverTest Core/Verification/ForwardDynamicsVerifierTest)
if(NOT SPACETIME_UNIT_TESTS)
  list(JOIN SPACETIME_SOLVE_TEST_FILES "|" _solve_files)
  list(FILTER SPACETIME_TEST_SOURCES INCLUDE REGEX ".*/(${_solve_files}|Support/[A-Za-z]+)\\.cpp$")
endif()
add_executable(spacetime_tests ${SPACETIME_TEST_SOURCES})
# Tests use the built-in components directly too (the same library the tool dlopens).
target_link_libraries(spacetime_tests PRIVATE spacetime spacetime_plugins nlohmann_json::nlohmann_json GTest::gtest_main)
target_include_directories(spacetime_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_precompile_headers(spacetime_tests PRIVATE ${PROJECT_SOURCE_DIR}/cmake/CommonHeaders.h <gtest/gtest.h>)
target_compile_definitions(spacetime_tests PRIVATE
  SPACETIME_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SPACETIME_TOOL_PATH="$<TARGET_FILE:spacetime-tool>"
  SPACETIME_EXAMPLE_PLUGIN_PATH="$<TARGET_FILE:spacetime_example_plugin>"
  SPACETIME_BINARY_DIR="${CMAKE_BINARY_DIR}")
add_dependencies(spacetime_tests spacetime-tool spacetime_plugins spacetime_example_plugin)
# Label unit, but label solve the tests that solve setups end to end and take over 10 s with the
# sanitizers (a second without): ./setup.sh test runs the unit tests in its sanitizer stage and
# leaves these to the optimized build.
set(SPACETIME_SOLVE_TESTS
  LuxoJump.*:LuxoJumpMesh.*:LuxoHurdle.*:DoublePendulumConvergence.*:DerivativeCheck.*:UrdfSetups.*:HumanSquatJump.*:HumanWalk.*:HumanSitToStand.*
  MeshRefinement.LuxoJump*:MeshRefinement.Limits*:SpacetimeTool.TheLawHoldsByDefault*
  SpacetimeTool.AContactBoundaryInsideAMeshInterval*:SpacetimeTool.TheModelsClampedRanges*
  SpacetimeTool.UnactuatedDynamicsFalseDrops*:FailureCauses.ACartForceTooWeak*:FailureCauses.AMinimumTimeSwingUp*
  SetupTemplate.NewOn*WritesA*:LbfgsPenaltySolver.SolvesParticleA*:ParticleSetups.A_Approaches*
  ForwardDynamicsVerifier.RestartsMakeAnUnstableBalance*:ToolInterruption.*)
list(JOIN SPACETIME_SOLVE_TESTS ":" SPACETIME_SOLVE_TESTS)
if(SPACETIME_UNIT_TESTS)
  gtest_discover_tests(spacetime_tests WORKING_DIRECTORY ${CMAKE_BINARY_DIR} DISCOVERY_TIMEOUT 60
                       TEST_FILTER "-${SPACETIME_SOLVE_TESTS}" PROPERTIES LABELS unit)
endif()
gtest_discover_tests(spacetime_tests WORKING_DIRECTORY ${CMAKE_BINARY_DIR} DISCOVERY_TIMEOUT 60
                     TEST_FILTER "${SPACETIME_SOLVE_TESTS}" PROPERTIES LABELS solve)

add_subdirectory(Malformed)
if(SPACETIME_FUZZ)
  add_subdirectory(Fuzz)  # libFuzzer harnesses of the readers (label fuzz)
endif()
add_subdirectory(Core/Verification)
add_subdirectory(Install)

# Cross-checks against OpenSim and Pinocchio (ctests labelled crosscheck, registered only where
# their Python venv exists; see Tests/CrossCheck/CMakeLists.txt).
add_subdirectory(CrossCheck)
add_subdirectory(Benchmarks)
add_subdirectory(Docs)
