#include "Core/Model/OsimWriter.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <random>
#include <map>
#include <set>
#include <sstream>

#include <Eigen/Geometry>
#include <spdlog/spdlog.h>

#include "Core/Common/Error.h"
#include "Core/Common/Text.h"
#include "Core/Model/Model.h"
#include "Core/Model/ModelDescription.h"
#include "Core/Model/OsimReader.h"
#include "Core/Common/AtomicFile.h"

namespace spacetime {
namespace {

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

/// A number as OpenSim reads it: shortest round-trip text; infinities as Inf / -Inf.
std::string number(double v) {
  if (std::isinf(v)) return v > 0 ? "Inf" : "-Inf";
  if (v == 0) return "0";  // also -0
  return formatDouble(v);
}

std::string numbers(std::initializer_list<double> values) {
  std::string out;
  for (double v : values) out += (out.empty() ? "" : " ") + number(v);
  return out;
}

std::string vec3(const Eigen::Vector3d& v) { return numbers({v[0], v[1], v[2]}); }

/// OpenSim's orientation: body-fixed X-Y-Z angles, R = Rx(a) Ry(b) Rz(c).
Eigen::Vector3d bodyFixedXYZ(const Eigen::Matrix3d& R) {
  // Eigen's eulerAngles(0, 1, 2) is exactly that convention; exact zeros for the identity.
  if (R.isIdentity(0)) return Eigen::Vector3d::Zero();
  return R.eulerAngles(0, 1, 2);
}

std::string framePath(const std::string& body) {
  return body == kGroundName ? "/ground" : "/bodyset/" + body;
}

const char* jointTag(JointType type) {
  switch (type) {
    case JointType::Pin: return "PinJoint";
    case JointType::Slider: return "SliderJoint";
    case JointType::Planar: return "PlanarJoint";
    case JointType::Ball: return "BallJoint";
    case JointType::Free: return "FreeJoint";
    case JointType::Weld: return "WeldJoint";
  }
  return "WeldJoint";
}

/// OpenSim component names cannot contain these (Component::finalizeFromProperties).
const std::string kInvalidInOpenSimNames = "\\*+ \t\n/";

/// The description with every name OpenSim cannot take made valid (invalid characters become
/// '_', then "_2", "_3", ... until unique among its kind); `renamed` lists what changed.
ModelDescription withOpenSimNames(const ModelDescription& d, std::vector<std::string>& renamed) {
  ModelDescription out = d;
  auto fix = [](const std::string& name) {
    std::string n = name;
    for (char& c : n)
      if (kInvalidInOpenSimNames.find(c) != std::string::npos) c = '_';
    return n;
  };
  // One map per kind: body, joint, coordinate, actuator, marker names.
  auto renamer = [&](const char* kind) {
    return [&renamed, fix, kind, used = std::set<std::string>(), map = std::map<std::string, std::string>()](
               const std::string& name) mutable {
      const auto it = map.find(name);
      if (it != map.end()) return it->second;
      std::string n = fix(name);
      if (n != name || used.count(n)) {
        const std::string base = n;
        for (int k = 2; used.count(n); ++k) n = base + "_" + std::to_string(k);
        renamed.push_back(std::string(kind) + " '" + name + "' -> '" + n + "'");
      }
      used.insert(n);
      map[name] = n;
      return n;
    };
  };
  auto body = renamer("body");
  auto joint = renamer("joint");
  auto coordinate = renamer("coordinate");
  auto actuator = renamer("actuator");
  auto marker = renamer("marker");
  auto bodyRef = [&](const std::string& b) { return b == kGroundName ? b : body(b); };
  for (auto& b : out.bodies) b.name = body(b.name);
  for (auto& j : out.joints) {
    j.name = joint(j.name);
    j.parent.body = bodyRef(j.parent.body);
    j.child.body = bodyRef(j.child.body);
    for (auto& c : j.coordinates) {
      c.name = coordinate(c.name);
      c.joint = j.name;
      c.path = "/jointset/" + j.name + "/" + c.name;
      if (c.actuated) c.actuator = actuator(c.actuator);
    }
  }
  for (auto& m : out.markers) {
    m.info.name = marker(m.info.name);
    m.info.body = bodyRef(m.info.body);
  }
  return out;
}

}  // namespace

std::string osimText(const ModelDescription& d, const std::string& comment) {
  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\" ?>\n";
  if (!comment.empty()) {
    std::string c = comment;
    for (size_t at; (at = c.find("--")) != std::string::npos;) c.replace(at, 2, "- -");
    o << "<!-- " << c << " -->\n";
  }
  o << "<OpenSimDocument Version=\"40000\">\n";
  o << "\t<Model name=\"" << escape(d.name) << "\">\n";
  o << "\t\t<gravity>" << vec3(d.gravity) << "</gravity>\n";
  o << "\t\t<Ground name=\"ground\" />\n";

  o << "\t\t<BodySet name=\"bodyset\">\n\t\t\t<objects>\n";
  for (const auto& b : d.bodies) {
    const auto& I = b.inertia;
    o << "\t\t\t\t<Body name=\"" << escape(b.name) << "\">\n"
      << "\t\t\t\t\t<mass>" << number(b.mass) << "</mass>\n"
      << "\t\t\t\t\t<mass_center>" << vec3(b.massCenter) << "</mass_center>\n"
      << "\t\t\t\t\t<inertia>" << numbers({I[0], I[1], I[2], I[3], I[4], I[5]}) << "</inertia>\n"
      << "\t\t\t\t</Body>\n";
  }
  o << "\t\t\t</objects>\n\t\t\t<groups />\n\t\t</BodySet>\n";

  o << "\t\t<JointSet name=\"jointset\">\n\t\t\t<objects>\n";
  for (const auto& j : d.joints) {
    const std::string tag = jointTag(j.type);
    const std::string parentFrame = j.parent.body + "_offset";
    const std::string childFrame = j.child.body + "_offset";
    o << "\t\t\t\t<" << tag << " name=\"" << escape(j.name) << "\">\n"
      << "\t\t\t\t\t<socket_parent_frame>" << escape(parentFrame) << "</socket_parent_frame>\n"
      << "\t\t\t\t\t<socket_child_frame>" << escape(childFrame) << "</socket_child_frame>\n";
    if (!j.coordinates.empty()) {
      o << "\t\t\t\t\t<coordinates>\n";
      for (const auto& c : j.coordinates) {
        o << "\t\t\t\t\t\t<Coordinate name=\"" << escape(c.name) << "\">\n"
          << "\t\t\t\t\t\t\t<default_value>" << number(c.defaultValue) << "</default_value>\n";
        if (std::isfinite(c.rangeMin) || std::isfinite(c.rangeMax))
          o << "\t\t\t\t\t\t\t<range>" << numbers({c.rangeMin, c.rangeMax}) << "</range>\n";
        o << "\t\t\t\t\t\t\t<clamped>" << (c.clamped ? "true" : "false") << "</clamped>\n"
          << "\t\t\t\t\t\t</Coordinate>\n";
      }
      o << "\t\t\t\t\t</coordinates>\n";
    }
    o << "\t\t\t\t\t<frames>\n";
    for (const auto* f : {&j.parent, &j.child}) {
      o << "\t\t\t\t\t\t<PhysicalOffsetFrame name=\"" << escape(f->body + "_offset") << "\">\n"
        << "\t\t\t\t\t\t\t<socket_parent>" << escape(framePath(f->body)) << "</socket_parent>\n"
        << "\t\t\t\t\t\t\t<translation>" << vec3(f->translation) << "</translation>\n"
        << "\t\t\t\t\t\t\t<orientation>" << vec3(bodyFixedXYZ(f->rotation)) << "</orientation>\n"
        << "\t\t\t\t\t\t</PhysicalOffsetFrame>\n";
    }
    o << "\t\t\t\t\t</frames>\n\t\t\t\t</" << tag << ">\n";
  }
  o << "\t\t\t</objects>\n\t\t\t<groups />\n\t\t</JointSet>\n";

  o << "\t\t<ForceSet name=\"forceset\">\n\t\t\t<objects>\n";
  for (const auto& j : d.joints)
    for (const auto& c : j.coordinates) {
      if (!c.actuated) continue;
      o << "\t\t\t\t<CoordinateActuator name=\"" << escape(c.actuator) << "\">\n"
        << "\t\t\t\t\t<coordinate>" << escape(c.name) << "</coordinate>\n"
        << "\t\t\t\t\t<optimal_force>" << number(c.optimalForce) << "</optimal_force>\n";
      if (std::isfinite(c.minControl)) o << "\t\t\t\t\t<min_control>" << number(c.minControl) << "</min_control>\n";
      if (std::isfinite(c.maxControl)) o << "\t\t\t\t\t<max_control>" << number(c.maxControl) << "</max_control>\n";
      o << "\t\t\t\t</CoordinateActuator>\n";
    }
  o << "\t\t\t</objects>\n\t\t\t<groups />\n\t\t</ForceSet>\n";

  o << "\t\t<MarkerSet name=\"markerset\">\n\t\t\t<objects>\n";
  for (const auto& m : d.markers)
    o << "\t\t\t\t<Marker name=\"" << escape(m.info.name) << "\">\n"
      << "\t\t\t\t\t<socket_parent_frame>" << escape(framePath(m.info.body)) << "</socket_parent_frame>\n"
      << "\t\t\t\t\t<location>" << vec3(m.info.location) << "</location>\n"
      << "\t\t\t\t</Marker>\n";
  o << "\t\t\t</objects>\n\t\t\t<groups />\n\t\t</MarkerSet>\n";
  o << "\t</Model>\n</OpenSimDocument>\n";
  return o.str();
}

void writeOsim(const ModelDescription& d, const std::string& path, const std::string& comment) {
  writeFileAtomically(path, osimText(d, comment));
}

std::vector<std::string> openSimWarnings(const ModelDescription& d) {
  std::vector<std::string> out;
  for (const auto& j : d.joints) {
    if (j.type == JointType::Weld) continue;
    const BodyDescription* body = nullptr;
    for (const auto& b : d.bodies)
      if (b.name == j.child.body) body = &b;
    if (!body || body->mass > 0) continue;
    bool massiveChild = false;
    for (const auto& k : d.joints)
      if (k.parent.body == body->name)
        for (const auto& b : d.bodies)
          if (b.name == k.child.body && b.mass > 0) massiveChild = true;
    if (!massiveChild)
      out.push_back("body '" + body->name + "' is massless, moved by joint '" + j.name +
                    "', and has no child body with mass: OpenSim 4 may refuse the model (\"terminal massless "
                    "body\"); give the link a small mass if OpenSim must load it");
  }
  return out;
}

ConversionReport convertToOsim(const std::string& in, const std::string& out) {
  std::string extension = std::filesystem::path(out).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension != ".osim") throw Error("convert writes OpenSim model files: '" + out + "' must end in .osim");
  const ModelDescription read = readModelDescription(in);
  Model::build(read);  // only models spacetime accepts, with errors located in IN
  if (!read.skipped.empty())
    spdlog::info("model '{}' ({}): skipped {}", read.name, in, joinNames(read.skipped, ", "));
  std::vector<std::string> renamed;
  const ModelDescription d = withOpenSimNames(read, renamed);
  const auto original = Model::build(d);
  ConversionReport report;
  report.modelName = d.name;
  report.numBodies = static_cast<int>(d.bodies.size());
  report.numJoints = static_cast<int>(d.joints.size());
  report.numCoordinates = original->numCoordinates();
  for (const auto& c : original->coordinates()) report.numActuators += c.actuated;
  report.numMarkers = static_cast<int>(d.markers.size());
  report.skipped = d.skipped;
  report.warnings = openSimWarnings(d);
  if (!renamed.empty())
    report.warnings.insert(report.warnings.begin(), "renamed for OpenSim (its names cannot contain \\ * + / or white "
                                                    "space): " + joinNames(renamed));
  const std::string text =
      osimText(d, "Converted by spacetime-tool convert from " + std::filesystem::path(in).filename().string() +
                      " (model '" + d.name + "'). Same bodies, joints, coordinates, actuators and markers.");

  // Read the written text back and compare the dynamics before anything is written at OUT.
  static int counter = 0;
  const auto check = std::filesystem::temp_directory_path() /
                     ("spacetime-convert-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".osim");
  writeFileAtomically(check.string(), text);
  std::unique_ptr<Model> converted;
  try {
    converted = Model::build(readOsim(check.string()));
  } catch (...) {
    std::filesystem::remove(check);
    throw;
  }
  std::filesystem::remove(check);
  const int n = original->numCoordinates();
  if (converted->numCoordinates() != n) throw Error("convert: internal error: the written model has another size");
  for (int k = 0; k < n; ++k)
    if (converted->coordinates()[k].name != original->coordinates()[k].name)
      throw Error("convert: internal error: coordinate order changed");
  auto a = original->createData();
  auto b = converted->createData();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  auto random = [&](double scale) {
    Eigen::VectorXd v(n);
    for (int i = 0; i < n; ++i) v[i] = scale * u(rng);
    return v;
  };
  auto relative = [](const Eigen::MatrixXd& x, const Eigen::MatrixXd& reference) {
    if (x.size() == 0) return 0.0;
    return (x - reference).cwiseAbs().maxCoeff() / std::max(1.0, reference.cwiseAbs().maxCoeff());
  };
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = random(M_PI), qd = random(3), qdd = random(10);
    Eigen::VectorXd tauA, tauB;
    Eigen::MatrixXd MA, MB;
    original->inverseDynamics(*a, q, qd, qdd, {}, tauA);
    converted->inverseDynamics(*b, q, qd, qdd, {}, tauB);
    original->massMatrix(*a, q, MA);
    converted->massMatrix(*b, q, MB);
    report.worstRelativeDifference =
        std::max({report.worstRelativeDifference, relative(tauB, tauA), relative(MB, MA)});
    ++report.statesCompared;
  }
  if (!(report.worstRelativeDifference <= 1e-10))
    throw Error("convert: internal error: the written .osim gives other dynamics (relative difference " +
                formatDouble(report.worstRelativeDifference) + ")");
  writeFileAtomically(out, text);
  return report;
}

}  // namespace spacetime
