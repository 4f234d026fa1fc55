# Installation and plugin-loading tests.
#
# 1. Test-only plugins (built in the main build, never installed) for the failure paths of
#    Registry::loadLibrary, used by Tests/Core/Component/PluginTest.cpp.
# 2. The `install` test: installs this build tree into a fresh prefix, builds
#    Plugins/ExamplePlugin out of tree against it with find_package(spacetime), and runs the
#    installed spacetime-tool with that plugin (InstallTest.cmake).

# Exports spacetime_plugin_register by hand and answers plugin ABI version 999.
add_library(spacetime_abi_mismatch_plugin SHARED AbiMismatchPlugin/AbiMismatchPlugin.cpp)
# Registers a second "Effort" (taken by the built-ins).
add_library(spacetime_duplicate_tag_plugin SHARED AbiMismatchPlugin/DuplicateTagPlugin.cpp)
target_link_libraries(spacetime_duplicate_tag_plugin PRIVATE spacetime)
# Throws spacetime::Error from inside its registration.
add_library(spacetime_throwing_plugin SHARED AbiMismatchPlugin/ThrowingPlugin.cpp)
target_link_libraries(spacetime_throwing_plugin PRIVATE spacetime)

target_compile_definitions(spacetime_tests PRIVATE
  SPACETIME_ABI_MISMATCH_PLUGIN_PATH="$<TARGET_FILE:spacetime_abi_mismatch_plugin>"
  SPACETIME_DUPLICATE_TAG_PLUGIN_PATH="$<TARGET_FILE:spacetime_duplicate_tag_plugin>"
  SPACETIME_THROWING_PLUGIN_PATH="$<TARGET_FILE:spacetime_throwing_plugin>"
  SPACETIME_CORE_LIBRARY_PATH="$<TARGET_FILE:spacetime>")
add_dependencies(spacetime_tests
  spacetime_abi_mismatch_plugin spacetime_duplicate_tag_plugin spacetime_throwing_plugin)

# The installed-package test. It installs what is built, so build first (ctest does not build).
add_test(NAME install.find_package_and_out_of_tree_plugin
  COMMAND ${CMAKE_COMMAND}
    -DSPACETIME_BINARY_DIR=${CMAKE_BINARY_DIR}
    -DSPACETIME_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
    -DSETUP_FILE=${CMAKE_CURRENT_SOURCE_DIR}/particle_A_smooth.xml
    -DGENERATOR=${CMAKE_GENERATOR}
    -DMAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DINSTALL_LIBDIR=${CMAKE_INSTALL_LIBDIR}
    -DBUILD_TYPE=$<IF:$<BOOL:$<CONFIG>>,$<CONFIG>,Release>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/InstallTest.cmake)
set_tests_properties(install.find_package_and_out_of_tree_plugin PROPERTIES
  LABELS install
  TIMEOUT 120
  # The test's prefix and out-of-tree build live in one folder of the build tree.
  RESOURCE_LOCK spacetime_install_test)
