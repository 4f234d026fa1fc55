# Cross-checks against OpenSim 4.6 and Pinocchio from PyPI.
#
# The programs the scripts drive are always built. The ctests (label `crosscheck`) are registered
# only when the cross-check venv exists at configure time (Tests/CrossCheck/setup_venv.sh makes
# it; `./setup.sh test`, and so `.ci/run`, runs that first). Where the venv exists the tests run
# and fail on any problem, a missing package included: nothing is skipped silently. Where it does
# not, they are not registered at all and configure says so.

# The C++ half of check_sto_with_opensim.py.
add_executable(spacetime_sto_crosscheck StoCrossCheck.cpp)
target_link_libraries(spacetime_sto_crosscheck PRIVATE spacetime GTest::gtest_main)
target_include_directories(spacetime_sto_crosscheck PRIVATE ${PROJECT_SOURCE_DIR})

# spacetime's inverse dynamics, mass matrix and marker positions at given states, as JSON.
add_executable(spacetime-model-eval spacetime_model_eval.cpp)
target_link_libraries(spacetime-model-eval PRIVATE spacetime nlohmann_json::nlohmann_json)
target_include_directories(spacetime-model-eval PRIVATE ${PROJECT_SOURCE_DIR})

set(SPACETIME_CROSSCHECK_VENV "${CMAKE_BINARY_DIR}/crosscheck-venv" CACHE PATH
    "Python venv with opensim, pin and example-robot-data (Tests/CrossCheck/setup_venv.sh); the crosscheck ctests exist only when it does")
set(_python "${SPACETIME_CROSSCHECK_VENV}/bin/python")
if(EXISTS "${_python}")
  set(_dir ${CMAKE_CURRENT_SOURCE_DIR})
  set(_bin ${CMAKE_BINARY_DIR}/bin)
  set(_work ${CMAKE_BINARY_DIR}/crosscheck)
  file(MAKE_DIRECTORY ${_work})
  add_test(NAME crosscheck_models_in_opensim
           COMMAND ${_python} ${_dir}/check_models_in_opensim.py)
  add_test(NAME crosscheck_sto_with_opensim
           COMMAND ${_python} ${_dir}/check_sto_with_opensim.py ${CMAKE_BINARY_DIR})
  # On the solutions the verification ctests write (their fixture), not solving every setup again.
  add_test(NAME crosscheck_solutions_with_opensim
           COMMAND ${_python} ${_dir}/check_solutions_with_opensim.py --bin ${_bin}
                   --solutions ${SPACETIME_SOLVED_SETUPS})
  set_tests_properties(crosscheck_solutions_with_opensim PROPERTIES FIXTURES_REQUIRED solved_setups)
  # (every row, contact rows too: their J^T F from OpenSim's station Jacobians)
  set(_tests crosscheck_models_in_opensim crosscheck_sto_with_opensim crosscheck_solutions_with_opensim
             crosscheck_urdf_with_pinocchio)
  add_test(NAME crosscheck_urdf_with_pinocchio
           COMMAND ${_python} ${_dir}/check_urdf_with_pinocchio.py --bin ${_bin})
  # Run in a scratch folder (OpenSim writes opensim.log into the current one).
  set_tests_properties(${_tests} PROPERTIES LABELS crosscheck WORKING_DIRECTORY ${_work} TIMEOUT 600)
  message(STATUS "spacetime cross-checks: on (${SPACETIME_CROSSCHECK_VENV}); ctest -L crosscheck runs them")
else()
  message(STATUS "spacetime cross-checks: off, not registered (no ${_python}; "
                 "run Tests/CrossCheck/setup_venv.sh and re-run cmake)")
endif()
