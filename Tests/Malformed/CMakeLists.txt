# The malformed-input corpus: one ctest per case (label `malformed`). Each case is a setup
# file here whose first line says which file and line the error must name and what it must say
# (see check_case.sh); a case that cannot carry that line (an empty or a missing setup) has it in
# CASE.expect instead. Models the cases point to are in models/, a fake plugin in plugins/.
file(GLOB SPACETIME_MALFORMED_SETUPS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.xml)
file(GLOB SPACETIME_MALFORMED_SIDECARS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.xml.expect)
foreach(sidecar IN LISTS SPACETIME_MALFORMED_SIDECARS)
  string(REGEX REPLACE "\\.expect$" "" setup "${sidecar}")
  list(APPEND SPACETIME_MALFORMED_SETUPS "${setup}")
endforeach()
list(REMOVE_DUPLICATES SPACETIME_MALFORMED_SETUPS)
list(SORT SPACETIME_MALFORMED_SETUPS)

foreach(setup IN LISTS SPACETIME_MALFORMED_SETUPS)
  get_filename_component(case_name "${setup}" NAME_WE)
  add_test(NAME malformed.${case_name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_case.sh $<TARGET_FILE:spacetime-tool> ${setup}
                   ${CMAKE_CURRENT_BINARY_DIR}/results/${case_name})
  set_tests_properties(malformed.${case_name} PROPERTIES LABELS malformed TIMEOUT 150)
endforeach()
