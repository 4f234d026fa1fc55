# The Python module `spacetime` (pybind11): the extension `_spacetime` and the pure-Python package
# files (spacetime/*.py), laid out in ${CMAKE_BINARY_DIR}/python/spacetime so that
# PYTHONPATH=${CMAKE_BINARY_DIR}/python imports it from the build tree. `pip install
# ./Bindings/python` builds the same targets through setup.py. Included by the top-level
# CMakeLists.txt when SPACETIME_PYTHON is ON (pybind11 and Python found).

set(SPACETIME_PYTHON_BUILD_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "Build-tree folder holding the spacetime package")
set(SPACETIME_PYTHON_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages CACHE STRING
    "Install folder (relative to the prefix) of the spacetime Python package")

# NO_EXTRAS: no link-time optimization (slow to link, nothing to gain here).
pybind11_add_module(_spacetime MODULE NO_EXTRAS
  src/Module.cpp src/BindComponents.cpp src/BindModel.cpp src/BindStudy.cpp src/PythonComponents.cpp)
target_link_libraries(_spacetime PRIVATE spacetime spdlog::spdlog)
target_include_directories(_spacetime PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_precompile_headers(_spacetime PRIVATE ${PROJECT_SOURCE_DIR}/cmake/CommonHeaders.h <pybind11/pybind11.h>
                          <pybind11/eigen.h> <pybind11/stl.h>)
# The module loads the built-in components at import: build them with it.
add_dependencies(_spacetime spacetime_plugins)

# Installed next to the package: find libspacetime relative to the module.
file(RELATIVE_PATH _spacetime_rpath
  ${CMAKE_INSTALL_PREFIX}/${SPACETIME_PYTHON_INSTALL_DIR}/spacetime ${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR})
if(_spacetime_rpath STREQUAL "")
  set(_spacetime_rpath ".")
endif()
set_target_properties(_spacetime PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${SPACETIME_PYTHON_BUILD_DIR}/spacetime
  INSTALL_RPATH "$ORIGIN/${_spacetime_rpath}")

# The Python files: symbolic links in the build tree (edits need no rebuild), copies when installed.
file(GLOB SPACETIME_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/spacetime/*.py)
file(MAKE_DIRECTORY ${SPACETIME_PYTHON_BUILD_DIR}/spacetime)
foreach(f ${SPACETIME_PYTHON_FILES})
  get_filename_component(name ${f} NAME)
  file(CREATE_LINK ${f} ${SPACETIME_PYTHON_BUILD_DIR}/spacetime/${name} SYMBOLIC)
endforeach()

install(TARGETS _spacetime LIBRARY DESTINATION ${SPACETIME_PYTHON_INSTALL_DIR}/spacetime)
install(FILES ${SPACETIME_PYTHON_FILES} DESTINATION ${SPACETIME_PYTHON_INSTALL_DIR}/spacetime)

# `spacetime-tool report RESULTS_DIR` runs `python -m spacetime.report` with this interpreter and
# this package (the installed one when it exists next to the tool, else the build tree's).
target_compile_definitions(spacetime-tool PRIVATE
  SPACETIME_PYTHON_EXECUTABLE="${Python_EXECUTABLE}"
  SPACETIME_PYTHON_BUILD_PATH="${SPACETIME_PYTHON_BUILD_DIR}"
  SPACETIME_PYTHON_INSTALL_PATH="${SPACETIME_PYTHON_INSTALL_DIR}")
