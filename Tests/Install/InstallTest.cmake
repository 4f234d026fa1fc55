# The `install` test (cmake -P): the installed package works for a plugin author.
#
#   1. cmake --install <build tree> --prefix WORK_DIR/prefix (a fresh prefix every run);
#   2. checks the installed layout (headers, libraries, package config, Models, Setups);
#   3. runs the installed spacetime-tool on the installed Setups/particle_A.xml;
#   4. configures and builds Plugins/ExamplePlugin OUT OF TREE with
#      CMAKE_PREFIX_PATH=WORK_DIR/prefix (find_package(spacetime) only, no build-tree paths);
#   5. runs the installed tool with --library <that plugin> on particle_A_smooth.xml (copied
#      next to the installed Setups) and checks summary.json's objective_breakdown has "smooth".
#
# Inputs (-D): SPACETIME_BINARY_DIR, SPACETIME_SOURCE_DIR, WORK_DIR, SETUP_FILE, GENERATOR,
# MAKE_PROGRAM, CXX_COMPILER, BUILD_TYPE, INSTALL_LIBDIR (the main build's CMAKE_INSTALL_LIBDIR).
cmake_minimum_required(VERSION 3.22)

foreach(var SPACETIME_BINARY_DIR SPACETIME_SOURCE_DIR WORK_DIR SETUP_FILE GENERATOR)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "InstallTest.cmake: -D${var}=... is required")
  endif()
endforeach()
if(NOT BUILD_TYPE)
  set(BUILD_TYPE Release)
endif()

set(prefix ${WORK_DIR}/prefix)
set(plugin_build ${WORK_DIR}/example_plugin_build)

# Runs a command; on failure prints its output and stops the test.
function(run_step name)
  execute_process(COMMAND ${ARGN}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " command "${ARGN}")
    message(FATAL_ERROR "install test: ${name} failed (exit ${rc})\n  command: ${command}\n"
                        "--- stdout ---\n${out}\n--- stderr ---\n${err}")
  endif()
  set(step_output "${out}" PARENT_SCOPE)
endfunction()

function(expect_exists path)
  if(NOT EXISTS "${path}")
    message(FATAL_ERROR "install test: expected '${path}' in the installed tree")
  endif()
endfunction()

# Reads summary.json and checks the solve succeeded and objective_breakdown has each entry.
function(check_summary file)
  expect_exists(${file})
  file(READ ${file} json)
  string(JSON success ERROR_VARIABLE json_error GET "${json}" success)
  if(json_error OR NOT success)
    message(FATAL_ERROR "install test: ${file}: success is not true (${json_error})\n${json}")
  endif()
  foreach(entry IN LISTS ARGN)
    string(JSON value ERROR_VARIABLE json_error GET "${json}" objective_breakdown ${entry})
    if(json_error)
      message(FATAL_ERROR "install test: ${file}: objective_breakdown has no '${entry}' (${json_error})\n${json}")
    endif()
    message(STATUS "${file}: objective_breakdown.${entry} = ${value}")
  endforeach()
endfunction()

# 1. A fresh prefix.
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})
run_step("cmake --install" ${CMAKE_COMMAND} --install ${SPACETIME_BINARY_DIR} --prefix ${prefix}
         --config ${BUILD_TYPE})

# 2. The layout.
if(NOT INSTALL_LIBDIR)
  set(INSTALL_LIBDIR lib)
endif()
set(libdir ${prefix}/${INSTALL_LIBDIR})
foreach(path
    include/spacetime/Core/Problem/Objective.h
    include/spacetime/Core/Component/Plugin.h
    include/spacetime/Core/Component/Registry.h
    bin/spacetime-tool
    share/spacetime/Models/particle.osim
    share/spacetime/Setups/particle_A.xml)
  expect_exists(${prefix}/${path})
endforeach()
foreach(path libspacetime.so libspacetime_plugins.so cmake/spacetime/spacetimeConfig.cmake
             cmake/spacetime/spacetimeConfigVersion.cmake cmake/spacetime/spacetimeTargets.cmake)
  expect_exists(${libdir}/${path})
endforeach()
# Results of runs in the source tree are not part of the package.
if(EXISTS ${prefix}/share/spacetime/Setups/results)
  message(FATAL_ERROR "install test: share/spacetime/Setups/results was installed (run results of the source tree)")
endif()
# Test-only libraries stay in the build tree.
file(GLOB test_only_libraries ${libdir}/libspacetime_example_plugin* ${libdir}/libspacetime_abi_mismatch_plugin*
     ${libdir}/libspacetime_duplicate_tag_plugin* ${libdir}/libspacetime_throwing_plugin*)
if(test_only_libraries)
  message(FATAL_ERROR "install test: test-only or example libraries were installed: ${test_only_libraries}")
endif()
# The installed tool and libraries find each other relative to themselves, not in the build tree.
foreach(binary ${prefix}/bin/spacetime-tool ${libdir}/libspacetime.so ${libdir}/libspacetime_plugins.so)
  file(READ_ELF ${binary} RPATH rpath RUNPATH runpath CAPTURE_ERROR elf_error)
  string(FIND "${rpath}${runpath}" "${SPACETIME_BINARY_DIR}" at)
  if(NOT elf_error AND NOT at EQUAL -1)
    message(FATAL_ERROR "install test: ${binary} has a run path into the build tree: '${rpath}${runpath}'")
  endif()
endforeach()
file(READ_ELF ${prefix}/bin/spacetime-tool RPATH rpath RUNPATH runpath CAPTURE_ERROR elf_error)
if(NOT elf_error AND NOT "${rpath}${runpath}" MATCHES "\\$ORIGIN")
  message(FATAL_ERROR "install test: the installed spacetime-tool has no $ORIGIN run path ('${rpath}${runpath}')")
endif()

# 3. The installed tool runs the installed setup (model_file ../Models/particle.osim).
run_step("installed spacetime-tool on Setups/particle_A.xml"
  ${prefix}/bin/spacetime-tool --log-level warn --results-dir ${WORK_DIR}/results_particle_A
  ${prefix}/share/spacetime/Setups/particle_A.xml)
check_summary(${WORK_DIR}/results_particle_A/summary.json fuel)

# 4. The example plugin, out of tree, against the installed package only.
set(generator_args -G ${GENERATOR})
if(MAKE_PROGRAM)
  list(APPEND generator_args -DCMAKE_MAKE_PROGRAM=${MAKE_PROGRAM})
endif()
if(CXX_COMPILER)
  list(APPEND generator_args -DCMAKE_CXX_COMPILER=${CXX_COMPILER})
endif()
run_step("configuring Plugins/ExamplePlugin out of tree"
  ${CMAKE_COMMAND} -S ${SPACETIME_SOURCE_DIR}/Plugins/ExamplePlugin -B ${plugin_build} ${generator_args}
  -DCMAKE_BUILD_TYPE=${BUILD_TYPE}
  -DCMAKE_PREFIX_PATH=${prefix}
  -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON
  -DCMAKE_EXPORT_COMPILE_COMMANDS=ON)
run_step("building Plugins/ExamplePlugin out of tree" ${CMAKE_COMMAND} --build ${plugin_build} --config ${BUILD_TYPE})

# It found the installed config, and got spacetime::spacetime's usage requirements from it.
file(STRINGS ${plugin_build}/CMakeCache.txt spacetime_dir_line REGEX "^spacetime_DIR:")
string(REGEX REPLACE "^spacetime_DIR:[A-Z]+=" "" spacetime_dir "${spacetime_dir_line}")
file(REAL_PATH "${spacetime_dir}" spacetime_dir)
file(REAL_PATH "${libdir}/cmake/spacetime" expected_dir)
if(NOT spacetime_dir STREQUAL expected_dir)
  message(FATAL_ERROR "install test: the out-of-tree plugin found spacetime in '${spacetime_dir}', not '${expected_dir}'")
endif()
if(EXISTS ${plugin_build}/compile_commands.json)
  file(READ ${plugin_build}/compile_commands.json compile_commands)
  foreach(flag "-UNDEBUG" "${prefix}/include/spacetime")
    string(FIND "${compile_commands}" "${flag}" at)
    if(at EQUAL -1)
      message(FATAL_ERROR "install test: the out-of-tree plugin was compiled without '${flag}':\n${compile_commands}")
    endif()
  endforeach()
  string(FIND "${compile_commands}" "${SPACETIME_SOURCE_DIR}/Core" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "install test: the out-of-tree plugin was compiled against the source tree:\n${compile_commands}")
  endif()
endif()
file(GLOB_RECURSE plugin_library ${plugin_build}/libspacetime_example_plugin.so)
if(NOT plugin_library)
  message(FATAL_ERROR "install test: no libspacetime_example_plugin.so under ${plugin_build}")
endif()
list(GET plugin_library 0 plugin_library)

# 5. The installed tool with the out-of-tree plugin. The setup sits next to the installed
#    Setups so that its model_file (../Models/particle.osim) is the installed model.
file(COPY ${SETUP_FILE} DESTINATION ${prefix}/share/spacetime/Setups)
get_filename_component(setup_name ${SETUP_FILE} NAME)
run_step("installed spacetime-tool --library <out-of-tree plugin> ${setup_name}"
  ${prefix}/bin/spacetime-tool --log-level warn --library ${plugin_library}
  --results-dir ${WORK_DIR}/results_smooth ${prefix}/share/spacetime/Setups/${setup_name})
check_summary(${WORK_DIR}/results_smooth/summary.json fuel smooth)
file(READ ${WORK_DIR}/results_smooth/summary.json json)
string(JSON model GET "${json}" model)
file(REAL_PATH "${model}" model)
file(REAL_PATH "${prefix}/share/spacetime/Models/particle.osim" installed_model)
if(NOT model STREQUAL installed_model)
  message(FATAL_ERROR "install test: the setup used the model '${model}', not the installed one")
endif()

message(STATUS "install test passed: prefix ${prefix}, plugin ${plugin_library}")
