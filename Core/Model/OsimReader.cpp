#include "Core/Model/OsimReader.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <tinyxml2.h>

#include "Core/Common/Error.h"
#include "Core/Common/InputLimits.h"
#include "Core/Common/Text.h"
#include "Core/Common/XmlError.h"
#include "Core/Model/OsimElementReader.h"

namespace spacetime {
namespace {

using tinyxml2::XMLElement;

/// Children of <Model> that mean nothing for the dynamics (documentation and bookkeeping; OpenSim
/// itself does not scale by the units). They are read past without a note.
const std::set<std::string> kModelMetadata = {"credits", "publications", "length_units",
                                              "force_units", "assembly_accuracy"};

/// A PhysicalOffsetFrame owned by a joint, before its parent is resolved.
struct OffsetFrame {
  std::string path;          ///< absolute, "/jointset/<joint>/<frame>"
  std::string parentPath;    ///< absolute path of its socket_parent
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  const XMLElement* element = nullptr;
  const XMLElement* parentElement = nullptr;  ///< the socket_parent element, for errors
};

/// A joint as read, before its socket paths are resolved to bodies.
struct PendingJoint {
  JointDescription description;
  std::string parentPath, childPath;  ///< absolute
  const XMLElement* parentElement = nullptr;
  const XMLElement* childElement = nullptr;
};

/// Rotation for OpenSim's orientation property: body-fixed (intrinsic) x-y-z angles,
/// R = Rx(a) Ry(b) Rz(c) (SimTK::Rotation(BodyRotationSequence, a, XAxis, b, YAxis, c, ZAxis)).
Eigen::Matrix3d bodyFixedXYZ(const Eigen::Vector3d& angles) {
  return (Eigen::AngleAxisd(angles[0], Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(angles[1], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(angles[2], Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

/// Resolves a component path against the absolute path of the component that owns the socket
/// (OpenSim's rule: a relative socket path starts at the socket's owner). Returns "" for a path
/// that climbs above the root.
std::string absolutePath(const std::string& owner, const std::string& path) {
  const std::string joined = (!path.empty() && path[0] == '/') ? path : owner + "/" + path;
  std::vector<std::string> parts;
  size_t start = 0;
  while (start <= joined.size()) {
    size_t end = joined.find('/', start);
    if (end == std::string::npos) end = joined.size();
    const std::string part = joined.substr(start, end - start);
    if (part == "..") {
      if (parts.empty()) return "";
      parts.pop_back();
    } else if (!part.empty() && part != ".") {
      parts.push_back(part);
    }
    start = end + 1;
  }
  std::string out;
  for (const auto& part : parts) out += "/" + part;
  return out.empty() ? "/" : out;
}

/// The model file read element by element into a ModelDescription.
class Reader : OsimElementReader {
 public:
  explicit Reader(std::string file) : OsimElementReader(std::move(file)) {}

  ModelDescription read() {
    if (!std::filesystem::exists(file_)) throw Error("model file not found: " + file_);
    tinyxml2::XMLDocument doc;
    if (doc.LoadFile(file_.c_str()) != tinyxml2::XML_SUCCESS) {
      if (doc.ErrorID() == tinyxml2::XML_ERROR_FILE_COULD_NOT_BE_OPENED ||
          doc.ErrorID() == tinyxml2::XML_ERROR_FILE_NOT_FOUND ||
          doc.ErrorID() == tinyxml2::XML_ERROR_FILE_READ_ERROR)
        throw Error("cannot read model file " + file_);
      throw InputError(file_, doc.ErrorLineNum(), "", xmlErrorMessage(doc));
    }
    const XMLElement* root = doc.RootElement();
    if (!root || std::string(root->Value()) != "OpenSimDocument")
      fail(root, "expected an OpenSim model file (root element OpenSimDocument)");
    const char* version = root->Attribute("Version");
    if (!version) fail(root, "missing attribute Version (OpenSim 4 files have Version=\"40000\" or later)");
    const auto versionNumber = parseInt(version);
    if (!versionNumber) fail(root, std::string("Version '") + version + "' is not an integer");
    if (*versionNumber < 40000)
      fail(root, "Version " + std::to_string(*versionNumber) +
                     " is an OpenSim 3 file; spacetime reads OpenSim 4 files (open and save it in "
                     "OpenSim 4 to convert it)");
    const XMLElement* model = nullptr;
    for (const XMLElement* c = root->FirstChildElement(); c; c = c->NextSiblingElement()) {
      if (std::string(c->Value()) != "Model") fail(c, "expected only a Model element here");
      if (model) fail(c, "more than one Model in the file");
      model = c;
    }
    if (!model) fail(root, "no Model element");
    readModel(model);
    return std::move(d_);
  }

 private:
  // ---------- Model ----------
  void readModel(const XMLElement* model) {
    d_.file = file_;
    const char* name = model->Attribute("name");
    d_.name = name ? name : std::filesystem::path(file_).stem().string();
    const XMLElement *bodySet = nullptr, *jointSet = nullptr, *forceSet = nullptr, *markerSet = nullptr;
    const std::vector<std::string> expected = {
        "gravity",       "Ground",       "BodySet",     "JointSet",           "ForceSet",
        "MarkerSet",     "ConstraintSet", "ContactGeometrySet", "ControllerSet", "ProbeSet",
        "ComponentSet",  "components",   "credits",     "publications",       "length_units",
        "force_units",   "assembly_accuracy"};
    for (const XMLElement* c = model->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string tag = c->Value();
      if (tag == "gravity") {
        d_.gravity = vec3(c);
      } else if (tag == "Ground") {
        readGround(c);
      } else if (tag == "BodySet") {
        bodySet = c;
      } else if (tag == "JointSet") {
        jointSet = c;
      } else if (tag == "ForceSet") {
        forceSet = c;
      } else if (tag == "MarkerSet") {
        markerSet = c;
      } else if (tag == "ConstraintSet") {
        requireEmpty(c, "constraints");
      } else if (tag == "ContactGeometrySet") {
        requireEmpty(c, "contact geometries");
      } else if (tag == "ComponentSet" || tag == "components") {
        requireEmpty(c, "extra model components");
      } else if (tag == "ControllerSet" || tag == "ProbeSet") {
        forEachObject(c, [&](const XMLElement* o) {
          const char* n = o->Attribute("name");
          noteSkipped(tag + " entry " + o->Value() + (n ? std::string(" '") + n + "'" : ""));
        });
      } else if (!kModelMetadata.count(tag)) {
        otherChild(c, expected);
      }
    }
    // Bodies first, then joints (their frames name bodies), then actuators (they name
    // coordinates), then markers (they name frames).
    if (bodySet) {
      // Counted first: a model of 10^5 bodies is refused before any is built.
      int count = 0;
      forEachObject(bodySet, [&](const XMLElement* o) {
        if (++count > inputLimits().bodies)
          fail(o, "body " + std::to_string(count) + " is " +
                      limitText(inputLimits().bodies, "bodies", "bodies"));
      });
      forEachObject(bodySet, [&](const XMLElement* o) { readBody(o); });
    }
    std::vector<PendingJoint> joints;
    if (jointSet) forEachObject(jointSet, [&](const XMLElement* o) { joints.push_back(readJoint(o)); });
    for (auto& j : joints) {
      j.description.parent = resolveFrame(j.parentPath, j.parentElement);
      j.description.child = resolveFrame(j.childPath, j.childElement);
      d_.joints.push_back(std::move(j.description));
    }
    if (forceSet) forEachObject(forceSet, [&](const XMLElement* o) { readForce(o); });
    if (markerSet) forEachObject(markerSet, [&](const XMLElement* o) { readMarker(o); });
    for (const auto& what : skippedOrder_) {
      const int n = skippedCounts_[what];
      d_.skipped.push_back(n > 1 ? what + " (x" + std::to_string(n) + ")" : what);
    }
  }

  void readGround(const XMLElement* ground) {
    groundName_ = ground->Attribute("name") ? trim(ground->Attribute("name")) : kGroundName;
    for (const XMLElement* c = ground->FirstChildElement(); c; c = c->NextSiblingElement()) {
      if (std::string(c->Value()) == "components")
        requireEmpty(c, "components attached to ground");
      else
        otherChild(c, {"components"});
    }
  }

  // ---------- bodies ----------
  void readBody(const XMLElement* e) {
    if (std::string(e->Value()) != "Body")
      fail(e, std::string("<") + e->Value() + "> is not supported in BodySet (expected Body)");
    BodyDescription b;
    b.name = nameOf(e);
    b.where = locationOf(e);
    if (b.name == groundName_ || b.name == kGroundName)
      fail(e, "a body cannot be named '" + b.name + "' (that is the ground's name)");
    for (const auto& other : d_.bodies)
      if (other.name == b.name) fail(e, "duplicate body name '" + b.name + "'");
    bool hasMass = false;
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string tag = c->Value();
      if (tag == "mass") {
        b.mass = number(c);
        if (b.mass < 0) fail(c, "mass must not be negative");
        hasMass = true;
      } else if (tag == "mass_center") {
        b.massCenter = vec3(c);
      } else if (tag == "inertia") {
        const auto v = numbers(c, 6);
        for (int i = 0; i < 6; ++i) b.inertia[i] = v[i];
      } else if (tag == "components") {
        requireEmpty(c, "components attached to bodies");
      } else {
        otherChild(c, {"mass", "mass_center", "inertia", "components"});
      }
    }
    if (!hasMass) fail(e, "Body '" + b.name + "' has no <mass>");
    d_.bodies.push_back(b);
  }

  // ---------- joints ----------
  PendingJoint readJoint(const XMLElement* e) {
    const std::string type = e->Value();
    PendingJoint j;
    JointDescription& jd = j.description;
    if (type == "PinJoint") {
      jd.type = JointType::Pin;
    } else if (type == "SliderJoint") {
      jd.type = JointType::Slider;
    } else if (type == "PlanarJoint") {
      jd.type = JointType::Planar;
    } else if (type == "WeldJoint") {
      jd.type = JointType::Weld;
    } else if (type == "BallJoint") {
      jd.type = JointType::Ball;
    } else if (type == "FreeJoint") {
      jd.type = JointType::Free;
    } else {
      const std::vector<std::string> known = {"PinJoint", "SliderJoint", "PlanarJoint", "BallJoint", "FreeJoint",
                                              "WeldJoint"};
      fail(e, "unsupported joint type <" + type + "> (supported: " + joinNames(known) + ")" +
                  didYouMean(type, known));
    }
    jd.name = nameOf(e);
    jd.where = locationOf(e);
    for (const auto& name : jointNames_)
      if (name == jd.name) fail(e, "duplicate joint name '" + jd.name + "'");
    jointNames_.push_back(jd.name);
    const std::string jointPath = "/jointset/" + jd.name;
    const XMLElement* coordinates = nullptr;
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string tag = c->Value();
      if (tag == "socket_parent_frame") {
        j.parentPath = socketPath(c, jointPath);
        j.parentElement = c;
      } else if (tag == "socket_child_frame") {
        j.childPath = socketPath(c, jointPath);
        j.childElement = c;
      } else if (tag == "coordinates") {
        coordinates = c;
      } else if (tag == "frames") {
        for (const XMLElement* f = c->FirstChildElement(); f; f = f->NextSiblingElement())
          readOffsetFrame(f, jointPath);
      } else {
        otherChild(c, {"socket_parent_frame", "socket_child_frame", "coordinates", "frames"});
      }
    }
    if (!j.parentElement) fail(e, type + " '" + jd.name + "' has no <socket_parent_frame>");
    if (!j.childElement) fail(e, type + " '" + jd.name + "' has no <socket_child_frame>");
    if (coordinates) {
      for (const XMLElement* c = coordinates->FirstChildElement(); c; c = c->NextSiblingElement()) {
        if (std::string(c->Value()) != "Coordinate") otherChild(c, {"Coordinate"});
        else jd.coordinates.push_back(readCoordinate(c, jd));
      }
    }
    const int needed = numCoordinatesOf(jd.type);
    if (static_cast<int>(jd.coordinates.size()) != needed)
      fail(coordinates ? coordinates : e,
           type + " '" + jd.name + "' needs " + std::to_string(needed) + " Coordinate" +
               (needed == 1 ? "" : "s") + " in <coordinates>, found " +
               std::to_string(jd.coordinates.size()));
    // Rotational or translational, by position in the joint (PlanarJoint: rz, tx, ty;
    // FreeJoint: rx, ry, rz, tx, ty, tz), as OpenSim decides it.
    for (size_t i = 0; i < jd.coordinates.size(); ++i)
      jd.coordinates[i].rotational = isRotationalCoordinate(jd.type, static_cast<int>(i));
    return j;
  }

  std::string socketPath(const XMLElement* e, const std::string& owner) const {
    const std::string text = word(e);
    const std::string path = absolutePath(owner, text);
    if (path.empty()) fail(e, "path '" + text + "' climbs above the model");
    return path;
  }

  void readOffsetFrame(const XMLElement* e, const std::string& jointPath) {
    if (std::string(e->Value()) != "PhysicalOffsetFrame")
      fail(e, std::string("<") + e->Value() +
                  "> is not supported in a joint's frames (expected PhysicalOffsetFrame)");
    OffsetFrame f;
    f.element = e;
    f.path = jointPath + "/" + nameOf(e);
    if (frames_.count(f.path)) fail(e, "duplicate frame name '" + nameOf(e) + "' in this joint");
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string tag = c->Value();
      if (tag == "socket_parent") {
        f.parentPath = socketPath(c, f.path);
        f.parentElement = c;
      } else if (tag == "translation") {
        f.translation = vec3(c);
      } else if (tag == "orientation") {
        f.rotation = bodyFixedXYZ(vec3(c));
      } else if (tag == "components") {
        requireEmpty(c, "components attached to frames");
      } else {
        otherChild(c, {"socket_parent", "translation", "orientation", "components"});
      }
    }
    if (!f.parentElement) fail(e, "PhysicalOffsetFrame '" + nameOf(e) + "' has no <socket_parent>");
    frames_[f.path] = f;
  }

  CoordinateInfo readCoordinate(const XMLElement* e, const JointDescription& joint) {
    CoordinateInfo c;
    c.name = nameOf(e);
    c.joint = joint.name;
    c.path = "/jointset/" + joint.name + "/" + c.name;
    for (const auto& other : coordinateNames_)
      if (other == c.name) fail(e, "duplicate coordinate name '" + c.name + "'");
    coordinateNames_.push_back(c.name);
    bool prescribed = false;
    const XMLElement* prescribedElement = nullptr;
    for (const XMLElement* p = e->FirstChildElement(); p; p = p->NextSiblingElement()) {
      const std::string tag = p->Value();
      if (tag == "default_value") {
        c.defaultValue = number(p);
      } else if (tag == "range") {
        const auto r = numbers(p, 2, true);
        if (r[0] > r[1]) fail(p, "range minimum is larger than its maximum");
        c.rangeMin = r[0];
        c.rangeMax = r[1];
      } else if (tag == "locked") {
        if (boolean(p))
          fail(p, "locked coordinates are not supported (coordinate '" + c.name +
                      "'); use a WeldJoint instead");
      } else if (tag == "prescribed") {
        prescribed = boolean(p);
        prescribedElement = p;
      } else if (tag == "default_speed_value") {
        number(p);  // validated; the initial speed of a forward simulation is not a model fact here
      } else if (tag == "clamped") {
        c.clamped = boolean(p);
      } else if (tag == "is_free_to_satisfy_constraints") {
        boolean(p);  // validated; no effect on the dynamics spacetime computes
      } else if (tag == "prescribed_function") {
        // Only used when prescribed is true, which is rejected below.
      } else {
        otherChild(p, {"default_value", "range", "clamped", "locked", "prescribed",
                       "prescribed_function", "default_speed_value", "is_free_to_satisfy_constraints"});
      }
    }
    if (prescribed)
      fail(prescribedElement, "prescribed coordinates are not supported (coordinate '" + c.name + "')");
    return c;
  }

  /// The body and pose of the frame at an absolute path: "/<ground>", "/bodyset/<body>", or a
  /// joint's offset frame "/jointset/<joint>/<frame>" (whose parent may be another such frame).
  BodyFrame resolveFrame(const std::string& path, const XMLElement* where, int depth = 0) const {
    if (depth > 32) fail(where, "offset frames form a cycle at '" + path + "'");
    if (path == "/" + groundName_) return BodyFrame{kGroundName, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity()};
    if (path.rfind("/bodyset/", 0) == 0) {
      const std::string name = path.substr(9);
      for (const auto& b : d_.bodies)
        if (b.name == name) return BodyFrame{name, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity()};
    }
    const auto it = frames_.find(path);
    if (it == frames_.end()) {
      std::vector<std::string> candidates = {"/" + groundName_};
      for (const auto& b : d_.bodies) candidates.push_back("/bodyset/" + b.name);
      for (const auto& [p, f] : frames_) candidates.push_back(p);
      const std::string given = textOf(where);
      fail(where, "no frame '" + given + "'" + (given != path ? " (resolved to '" + path + "')" : "") +
                      didYouMean(path, candidates) +
                      "; frames are /" + groundName_ + ", /bodyset/<body> or a joint's "
                      "PhysicalOffsetFrame");
    }
    const OffsetFrame& f = it->second;
    const BodyFrame parent = resolveFrame(f.parentPath, f.parentElement, depth + 1);
    BodyFrame out;
    out.body = parent.body;
    out.translation = parent.translation + parent.rotation * f.translation;
    out.rotation = parent.rotation * f.rotation;
    return out;
  }

  // ---------- forces ----------
  void readForce(const XMLElement* e) {
    const std::string type = e->Value();
    const std::string name = nameOf(e);
    if (type != "CoordinateActuator") {
      if (type.find("Muscle") != std::string::npos)
        fail(e, "muscles are not supported (" + type + " '" + name + "')");
      fail(e, "force type <" + type + "> is not supported ('" + name +
                  "'); the ForceSet may hold CoordinateActuator only");
    }
    for (const auto& other : forceNames_)
      if (other == name) fail(e, "duplicate force name '" + name + "'");
    forceNames_.push_back(name);
    std::string coordinate;
    const XMLElement* coordinateElement = nullptr;
    double optimalForce = 1, minControl = -INFINITY, maxControl = INFINITY;
    bool appliesForce = true;
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string tag = c->Value();
      if (tag == "coordinate") {
        coordinate = word(c);
        coordinateElement = c;
      } else if (tag == "optimal_force") {
        optimalForce = number(c);
        if (optimalForce <= 0) fail(c, "optimal_force must be positive");
      } else if (tag == "min_control") {
        minControl = number(c, true);
      } else if (tag == "max_control") {
        maxControl = number(c, true);
      } else if (tag == "appliesForce") {
        appliesForce = boolean(c);
      } else {
        otherChild(c, {"coordinate", "optimal_force", "min_control", "max_control", "appliesForce"});
      }
    }
    if (!coordinateElement) fail(e, "CoordinateActuator '" + name + "' has no <coordinate>");
    if (minControl > maxControl) fail(e, "min_control is larger than max_control");
    if (!appliesForce) {
      noteSkipped("disabled CoordinateActuator '" + name + "' (appliesForce false)");
      return;
    }
    CoordinateInfo* target = nullptr;
    for (auto& j : d_.joints)
      for (auto& c : j.coordinates)
        if (c.name == coordinate || c.path == coordinate) target = &c;
    if (!target)
      fail(coordinateElement, "no coordinate '" + coordinate + "'" + didYouMean(coordinate, coordinateNames_));
    if (target->actuated)
      fail(e, "coordinate '" + target->name + "' is already driven by CoordinateActuator '" +
                  target->actuator + "'");
    target->actuated = true;
    target->actuator = name;
    target->optimalForce = optimalForce;
    target->minControl = minControl;
    target->maxControl = maxControl;
  }

  // ---------- markers ----------
  void readMarker(const XMLElement* e) {
    if (std::string(e->Value()) != "Marker")
      fail(e, std::string("<") + e->Value() + "> is not supported in MarkerSet (expected Marker)");
    MarkerDescription m;
    m.info.name = nameOf(e);
    m.where = locationOf(e);
    for (const auto& other : d_.markers)
      if (other.info.name == m.info.name) fail(e, "duplicate marker name '" + m.info.name + "'");
    const std::string markerPath = "/markerset/" + m.info.name;
    std::string parentPath;
    const XMLElement* parentElement = nullptr;
    Eigen::Vector3d location = Eigen::Vector3d::Zero();
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string tag = c->Value();
      if (tag == "socket_parent_frame") {
        parentPath = socketPath(c, markerPath);
        parentElement = c;
      } else if (tag == "location") {
        location = vec3(c);
      } else if (tag == "fixed") {
        boolean(c);  // validated; only marker-fitting tools use it
      } else {
        otherChild(c, {"socket_parent_frame", "location", "fixed"});
      }
    }
    if (!parentElement) fail(e, "Marker '" + m.info.name + "' has no <socket_parent_frame>");
    const BodyFrame frame = resolveFrame(parentPath, parentElement);
    m.info.body = frame.body;
    m.info.location = frame.translation + frame.rotation * location;
    d_.markers.push_back(m);
  }

  std::string groundName_ = kGroundName;
  ModelDescription d_;
  std::map<std::string, OffsetFrame> frames_;
  std::vector<std::string> jointNames_, coordinateNames_, forceNames_;
};

}  // namespace

ModelDescription readOsim(const std::string& path) { return Reader(path).read(); }

}  // namespace spacetime
