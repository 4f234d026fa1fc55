# The built-in components. They register exactly as an outside plugin does (SPACETIME_PLUGIN in
# RegisterBuiltins.cpp), and the tool loads this library at run time.
# ExamplePlugin/ is not built in: it is the template users copy, built as a library of its own.
file(GLOB_RECURSE SPACETIME_PLUGIN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER SPACETIME_PLUGIN_SOURCES EXCLUDE REGEX ".*/ExamplePlugin/.*")
add_library(spacetime_plugins SHARED ${SPACETIME_PLUGIN_SOURCES})
target_link_libraries(spacetime_plugins PRIVATE spacetime PkgConfig::IPOPT ${SUITESPARSE_AMD_LIBRARY}
                                                ${SUITESPARSE_LDL_LIBRARY})
target_include_directories(spacetime_plugins PRIVATE ${SUITESPARSE_INCLUDE_DIR})
target_precompile_headers(spacetime_plugins PRIVATE ${PROJECT_SOURCE_DIR}/cmake/CommonHeaders.h)
install(TARGETS spacetime_plugins LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
