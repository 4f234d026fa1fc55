# A spacetime plugin: copy this folder to start your own.
#
# Out of tree, against an installed spacetime:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/where/spacetime/is/installed && cmake --build build
#   spacetime-tool --library build/libspacetime_example_plugin.so setup.xml
cmake_minimum_required(VERSION 3.22)
if(NOT TARGET spacetime)  # out of tree: use the installed package
  project(spacetime_example_plugin LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 17)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release)
  endif()
  find_package(spacetime CONFIG REQUIRED)
  set(SPACETIME_TARGET spacetime::spacetime)
else()
  set(SPACETIME_TARGET spacetime)
endif()

add_library(spacetime_example_plugin SHARED SquaredAcceleration.cpp)
target_link_libraries(spacetime_example_plugin PRIVATE ${SPACETIME_TARGET})
