# The README's command lines, run as written (readme_commands.py): the README stays true.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME docs.readme_commands
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/readme_commands.py ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR})
  set_tests_properties(docs.readme_commands PROPERTIES LABELS docs TIMEOUT 600)
endif()
# And its code blocks (readme_blocks.py): setups solved or built, Python run, C++ compiled.
if(Python3_Interpreter_FOUND AND SPACETIME_PYTHON)
  add_test(NAME docs.readme_blocks
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/readme_blocks.py ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}
            ${CMAKE_CXX_COMPILER})
  set_tests_properties(docs.readme_blocks PROPERTIES LABELS docs TIMEOUT 600)
endif()
