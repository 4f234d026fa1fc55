// spacetime-model-eval: prints spacetime's dynamics of a model at given states, for the
// cross-check scripts (Tests/CrossCheck/check_urdf_with_pinocchio.py compares them with
// Pinocchio). Built with the tests; not installed.
//
//   spacetime-model-eval MODEL [STATES.json]
//
// STATES.json (default: none): {"states": [{"q": [...], "qd": [...], "qdd": [...]}, ...]} in
// spacetime's coordinate order. Prints one JSON document on stdout:
//   {"name", "coordinates": [{"name", "joint", "rotational", "actuated", "range": [lo, hi],
//    "min_force", "max_force"}], "markers": [{"name", "body"}], "bodies": [...],
//    "results": [{"tau": [...], "M": [[...]], "markers": [[x, y, z], ...]}]}
// Numbers are written with 17 significant digits (they read back exactly). Infinite ranges are
// written as null. Exit code 2 and the error on stderr (FILE:LINE: error: ...) when the model
// cannot be loaded, 1 for other errors.
#include <cmath>
#include <fstream>
#include <iostream>

#include <nlohmann/json.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "Core/Common/Error.h"
#include "Core/Model/Model.h"

using nlohmann::json;

namespace {

json finiteOrNull(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

Eigen::VectorXd vectorOf(const json& j, int n, const char* what) {
  if (!j.is_array() || static_cast<int>(j.size()) != n)
    throw spacetime::Error(std::string("state entry '") + what + "' must be an array of " + std::to_string(n) +
                           " numbers");
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = j[i].get<double>();
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::cerr << "usage: spacetime-model-eval MODEL [STATES.json]\n";
    return 1;
  }
  // Log lines (the model's "skipped ..." info line) go to stderr; stdout is the JSON.
  spdlog::set_default_logger(spdlog::stderr_color_mt("spacetime-model-eval"));
  spdlog::set_pattern("[%l] %v");
  std::unique_ptr<spacetime::Model> model;
  try {
    model = spacetime::Model::load(argv[1]);
  } catch (const spacetime::Error& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
  try {
    const int n = model->numCoordinates();
    json out;
    out["name"] = model->name();
    out["coordinates"] = json::array();
    for (const auto& c : model->coordinates()) {
      const double a = c.optimalForce * c.minControl, b = c.optimalForce * c.maxControl;
      out["coordinates"].push_back({{"name", c.name},
                                    {"joint", c.joint},
                                    {"rotational", c.rotational},
                                    {"actuated", c.actuated},
                                    {"range", {finiteOrNull(c.rangeMin), finiteOrNull(c.rangeMax)}},
                                    {"min_force", c.actuated ? finiteOrNull(a) : json(nullptr)},
                                    {"max_force", c.actuated ? finiteOrNull(b) : json(nullptr)}});
    }
    out["markers"] = json::array();
    for (const auto& m : model->markers()) out["markers"].push_back({{"name", m.name}, {"body", m.body}});
    out["bodies"] = model->bodyNames();
    out["results"] = json::array();
    if (argc == 3) {
      std::ifstream in(argv[2]);
      if (!in) throw spacetime::Error(std::string("cannot read ") + argv[2]);
      const json states = json::parse(in);
      auto data = model->createData();
      Eigen::VectorXd tau;
      Eigen::MatrixXd M;
      for (const auto& s : states.at("states")) {
        const Eigen::VectorXd q = vectorOf(s.at("q"), n, "q");
        const Eigen::VectorXd qd = vectorOf(s.at("qd"), n, "qd");
        const Eigen::VectorXd qdd = vectorOf(s.at("qdd"), n, "qdd");
        model->inverseDynamics(*data, q, qd, qdd, {}, tau);
        model->massMatrix(*data, q, M);
        json r;
        r["tau"] = std::vector<double>(tau.data(), tau.data() + n);
        r["M"] = json::array();
        for (int i = 0; i < n; ++i) {
          std::vector<double> row(n);
          for (int j = 0; j < n; ++j) row[j] = M(i, j);
          r["M"].push_back(row);
        }
        r["markers"] = json::array();
        for (int k = 0; k < static_cast<int>(model->markers().size()); ++k) {
          const Eigen::Vector3d p = model->markerPosition(*data, q, k);
          r["markers"].push_back({p[0], p[1], p[2]});
        }
        out["results"].push_back(r);
      }
    }
    std::cout << out.dump() << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
