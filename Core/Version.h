#pragma once
/// The version of spacetime (kept in step with project() in CMakeLists.txt).
#define SPACETIME_VERSION_STRING "0.1.0"
