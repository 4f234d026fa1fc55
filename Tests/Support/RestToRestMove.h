#pragma once
/// @file A one-coordinate model's move from rest at x = 0 to rest at x = 1 under a bound on its
/// generalized force (Models/block.osim, Models/sliding_mass.osim) on a Hermite-Simpson mesh:
/// the components of tests that build a SpacetimeProblem themselves (the objective is theirs).
#include <memory>
#include <string>
#include <vector>

#include "Core/Model/Model.h"
#include "Plugins/Constraints/GeneralizedForceBounds.h"
#include "Plugins/Constraints/PoseAtTime.h"
#include "Plugins/Parameterizations/HermiteSimpsonCollocation.h"

namespace spacetime::test {

struct RestToRestMove {
  std::unique_ptr<Model> model;
  HermiteSimpsonCollocation mesh;
  PoseAtTime start, end;
  GeneralizedForceBounds limit;

  /// Models/<modelFile> on `intervals` intervals, |tau_x| <= force. Throws what Model::load throws.
  RestToRestMove(const std::string& modelFile, int intervals, double force)
      : model(Model::load(std::string(SPACETIME_SOURCE_DIR) + "/Models/" + modelFile)) {
    mesh.setName("mesh");
    mesh.num_intervals = intervals;
    start.setName("start");
    end.setName("end");
    end.time = std::string("end");
    for (PoseAtTime* pose : {&start, &end}) {
      pose->coordinates = std::vector<std::string>{"x"};
      pose->values = std::vector<double>{pose == &start ? 0.0 : 1.0};
      pose->speeds = std::vector<double>{0};
    }
    limit.setName("limit");
    limit.coordinates = std::vector<std::string>{"x"};
    limit.lower = std::vector<double>{-force};
    limit.upper = std::vector<double>{force};
  }
  /// The poses, then the bound.
  std::vector<Constraint*> constraints() { return {&start, &end, &limit}; }
};

}  // namespace spacetime::test
