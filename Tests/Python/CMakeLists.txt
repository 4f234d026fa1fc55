# pytest over the Python bindings, the Python-defined components and the report (ctest label
# python), run with the interpreter the module was built for and the build tree's package.
# test_report.py and test_study.py open their pages in headless Debian chromium, and test_study.py
# runs Dask (python3-distributed); setup.sh installs both.
set(SPACETIME_PYTEST_ENVIRONMENT
  "PYTHONPATH=${SPACETIME_PYTHON_BUILD_DIR}"
  "PYTHONDONTWRITEBYTECODE=1"
  "SPACETIME_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "SPACETIME_TOOL=$<TARGET_FILE:spacetime-tool>")
foreach(name test_bindings test_python_components test_report test_study)
  add_test(NAME python_${name}
    COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/${name}.py
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(python_${name} PROPERTIES
    LABELS python TIMEOUT 900 ENVIRONMENT "${SPACETIME_PYTEST_ENVIRONMENT}")
endforeach()
