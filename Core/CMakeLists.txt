# The core library: components, XML, registry, plugins, model, trajectories, NLP assembly, tool.
# It names no concrete objective, constraint or solver (those live in Plugins/).
file(GLOB_RECURSE SPACETIME_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER SPACETIME_CORE_SOURCES EXCLUDE REGEX ".*/Tool/spacetime_tool_main\\.cpp$")
add_library(spacetime SHARED ${SPACETIME_CORE_SOURCES})
target_include_directories(spacetime PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/spacetime>)
# Debian's Simbody is built without NDEBUG, and SimTK::State's layout depends on it (stack.md).
target_compile_options(spacetime PUBLIC -UNDEBUG -DEIGEN_NO_DEBUG)
target_compile_features(spacetime PUBLIC cxx_std_17)
target_compile_definitions(spacetime PRIVATE
  SPACETIME_PLUGIN_LIBRARY_NAME="$<TARGET_FILE_NAME:spacetime_plugins>")
# SUNDIALS static first, then Simbody; hide its symbols from Simbody's bundled CPodes (stack.md).
target_link_libraries(spacetime
  PUBLIC Eigen3::Eigen ${Simbody_LIBRARIES} spdlog::spdlog
  PRIVATE SUNDIALS::cvodes_static tinyxml2::tinyxml2 urdfdom::urdfdom_model nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS} Threads::Threads)
target_link_options(spacetime PRIVATE "LINKER:--exclude-libs,ALL")
find_package(Threads REQUIRED)
set_target_properties(spacetime PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
# Eigen and the standard library parsed once per target, not once per file (cmake/CommonHeaders.h;
# the Plugins, Tests and Bindings targets too): a third less build time (Tests/Benchmarks/RESULTS.md).
target_precompile_headers(spacetime PRIVATE ${PROJECT_SOURCE_DIR}/cmake/CommonHeaders.h)

add_executable(spacetime-tool Tool/spacetime_tool_main.cpp)
target_link_libraries(spacetime-tool PRIVATE spacetime CLI11::CLI11 spdlog::spdlog)
# The tool loads the built-in plugin library at run time; build it whenever the tool is built.
add_dependencies(spacetime-tool spacetime_plugins)

install(TARGETS spacetime spacetime-tool EXPORT spacetimeTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/spacetime/Core
  FILES_MATCHING PATTERN "*.h")
