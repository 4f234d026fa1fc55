#pragma once
// The headers nearly every translation unit includes, precompiled once per target (CMake's
// target_precompile_headers): Eigen and the standard library.
#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>
