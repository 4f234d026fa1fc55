#include "Core/Model/UrdfReader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <console_bridge/console.h>
#include <spdlog/spdlog.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include "Core/Common/Error.h"
#include "Core/Common/InputLimits.h"
#include "Core/Common/Text.h"
#include "Core/Common/XmlError.h"

namespace spacetime {
namespace {

using tinyxml2::XMLElement;
const double kInf = std::numeric_limits<double>::infinity();

/// Why an element URDF knows (or a common extension) is not supported.
const std::map<std::string, std::string> kUnsupportedReason = {
    {"mimic", "mimic joints couple coordinates"},
    {"transmission", "transmissions change how actuators drive joints"},
    {"gazebo", "Gazebo extensions set simulation physics (friction, damping, gravity, plugins)"},
    {"safety_controller", "joint safety controllers add soft limits and gains"},
    {"calibration", "joint calibration offsets"},
    {"dynamics", "joint damping and friction are forces spacetime does not model"},
    {"sensor", "sensors"},
    {"ros2_control", "ros2_control hardware descriptions"},
    {"attribute", "attributes URDF does not define (urdfdom would ignore them)"},
    {"element", "elements URDF does not define (urdfdom would ignore them)"},
};

/// Children of <link> about drawing, collision geometry and its contact coefficients (pybullet's
/// <contact>), collision checking and sensor self-filtering: spacetime has no contact with
/// geometry, so they are skipped and counted in the model's info line.
const std::set<std::string> kGeometryOnly = {"visual", "collision", "contact", "collision_checking",
                                             "self_collision_checking", "self_filter"};

/// Attributes outside URDF that are known to change nothing spacetime computes: `dont_collapse`
/// on joints (keep a fixed joint's frame when merging bodies: spacetime keeps every frame).
const std::set<std::string> kHarmlessAttributes = {"dont_collapse"};

/// Collects urdfdom's console messages while it parses (console_bridge is global: one parse at a
/// time).
class CapturedConsole : public console_bridge::OutputHandler {
 public:
  CapturedConsole() { console_bridge::useOutputHandler(this); }
  ~CapturedConsole() override { console_bridge::restorePreviousOutputHandler(); }
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) errors.push_back(text);
    else spdlog::debug("urdfdom: {}", text);
  }
  std::vector<std::string> errors;
};
std::mutex urdfdomMutex;

Eigen::Vector3d toEigen(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

Eigen::Matrix3d toEigen(const urdf::Rotation& r) {
  return Eigen::Quaterniond(r.w, r.x, r.y, r.z).toRotationMatrix();
}

/// The smallest rotation R with R * from = to (unit vectors); exactly the identity when they are
/// equal and a half turn about `perpendicular` when they are opposite.
Eigen::Matrix3d rotationTaking(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                               const Eigen::Vector3d& perpendicular) {
  if (to == from) return Eigen::Matrix3d::Identity();
  if (to == -from) return 2 * perpendicular * perpendicular.transpose() - Eigen::Matrix3d::Identity();
  return Eigen::Quaterniond::FromTwoVectors(from, to).toRotationMatrix();
}

/// One unsupported feature found by the scan.
struct Unsupported {
  std::string tag;   ///< element tag, or "attribute" / "element" for unknown ones
  std::string what;  ///< e.g. "<mimic> in joint 'finger2'"
  int line = 0;
};

class UrdfFileReader {
 public:
  explicit UrdfFileReader(std::string file) : file_(std::move(file)) {}

  ModelDescription read() {
    if (!std::filesystem::exists(file_)) throw Error("model file not found: " + file_);
    if (std::filesystem::is_directory(file_)) throw Error("cannot read model file " + file_ + ": it is a folder");
    std::ifstream in(file_, std::ios::binary);
    if (!in) throw Error("cannot read model file " + file_);
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    tinyxml2::XMLDocument doc;
    if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS)
      throw InputError(file_, doc.ErrorLineNum(), "", xmlErrorMessage(doc));
    const XMLElement* robot = doc.RootElement();
    if (!robot || std::string(robot->Value()) != "robot")
      fail(robot, "expected a URDF file (root element <robot>)");
    scanRobot(robot);
    reportUnsupported();
    checkTree();
    parseWithUrdfdom(text);
    build();
    return std::move(d_);
  }

 private:
  /// A <joint> as the scan saw it: its elements, type and link names.
  struct ScannedJoint {
    const XMLElement* element = nullptr;
    std::string type, parent, child;
    const XMLElement *parentElement = nullptr, *childElement = nullptr;
    const XMLElement *axisElement = nullptr, *limitElement = nullptr;
  };

  // ---------- errors and element paths ----------
  [[noreturn]] void fail(const XMLElement* e, const std::string& message) const {
    throw InputError(file_, e ? e->GetLineNum() : 0, e ? pathOf(e) : "", message);
  }

  static std::string pathOf(const XMLElement* e) { return xmlElementPath(e); }

  static ModelFileLocation locationOf(const XMLElement* e) { return {e->GetLineNum(), pathOf(e)}; }

  void noteSkipped(const std::string& what) {
    if (skippedCounts_[what]++ == 0) skippedOrder_.push_back(what);
  }

  void unsupported(const std::string& tag, const std::string& what, const XMLElement* e) {
    unsupported_.push_back({tag, what, e->GetLineNum()});
  }

  // ---------- attributes and numbers ----------
  /// Every attribute of `e` should be one of `allowed` (xmlns declarations and kHarmlessAttributes
  /// always are); the others are collected as unsupported (urdfdom would ignore them: a misspelt
  /// xyz would silently be zero).
  void checkAttributes(const XMLElement* e, const std::vector<std::string>& allowed, const std::string& owner = "") {
    for (const tinyxml2::XMLAttribute* a = e->FirstAttribute(); a; a = a->Next()) {
      const std::string name = a->Name();
      if (name == "xmlns" || name.rfind("xmlns:", 0) == 0 || kHarmlessAttributes.count(name)) continue;
      if (std::find(allowed.begin(), allowed.end(), name) == allowed.end())
        unsupported("attribute", "'" + name + "' on <" + e->Value() + ">" + (owner.empty() ? "" : " in " + owner) +
                                     didYouMean(name, allowed), e);
    }
  }

  std::string requiredAttribute(const XMLElement* e, const char* name) const {
    const char* v = e->Attribute(name);
    if (!v || trim(v).empty()) fail(e, std::string("<") + e->Value() + "> needs a " + name + " attribute");
    return trim(v);
  }

  /// Exactly `count` finite numbers in attribute `name` of `e`.
  std::vector<double> numbers(const XMLElement* e, const char* name, size_t count) const {
    const std::string text = trim(e->Attribute(name));
    const auto words = splitWhitespace(text);
    if (words.size() != count)
      fail(e, std::string("attribute ") + name + ": expected " + std::to_string(count) +
                  (count == 1 ? " number" : " numbers") + ", found " + std::to_string(words.size()) + " ('" +
                  text + "')");
    std::vector<double> out;
    for (const auto& w : words) {
      const auto v = parseDouble(w);
      if (!v || !std::isfinite(*v)) fail(e, std::string("attribute ") + name + ": '" + w + "' is not a finite number");
      out.push_back(*v);
    }
    return out;
  }
  /// Checks the numbers of the attributes `names` of `e` that are present.
  void checkNumbers(const XMLElement* e, const std::vector<std::pair<const char*, size_t>>& names) const {
    for (const auto& [name, count] : names)
      if (e->Attribute(name)) numbers(e, name, count);
  }

  // ---------- the scan (tinyxml2): order, lines, strictness ----------
  void scanRobot(const XMLElement* robot) {
    checkAttributes(robot, {"name", "version"});
    d_.name = requiredAttribute(robot, "name");
    d_.file = file_;
    d_.gravity = kUrdfGravity;
    std::vector<std::string> linkOrJoint = {"link", "joint", "material"};
    int links = 0;  // counted first: a robot of 10^5 links is refused before any is built
    for (const XMLElement* c = robot->FirstChildElement("link"); c; c = c->NextSiblingElement("link"))
      if (++links > inputLimits().bodies)
        fail(c, "link " + std::to_string(links) + " is " + limitText(inputLimits().bodies, "bodies", "bodies"));
    for (const XMLElement* c = robot->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string tag = c->Value();
      if (tag == "link") {
        scanLink(c);
      } else if (tag == "joint") {
        scanJoint(c);
      } else if (tag == "material") {
        noteSkipped("<material>");
      } else {
        const char* name = c->Attribute("name");
        const std::string what = "<" + tag + ">" + (name ? std::string(" '") + name + "'" : "");
        if (kUnsupportedReason.count(tag)) unsupported(tag, what, c);
        else unsupported("element", what + didYouMean(tag, linkOrJoint), c);
      }
    }
  }

  void scanLink(const XMLElement* e) {
    const std::string name = requiredAttribute(e, "name");
    checkAttributes(e, {"name"}, "link '" + name + "'");
    if (links_.count(name)) fail(e, "duplicate link name '" + name + "' (first at line " +
                                        std::to_string(links_.at(name)->GetLineNum()) + ")");
    links_[name] = e;
    linkOrder_.push_back(name);
    const XMLElement* inertial = nullptr;
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string tag = c->Value();
      if (tag == "inertial") {
        if (inertial) fail(c, "link '" + name + "' has more than one <inertial>");
        inertial = c;
        scanInertial(c, name);
      } else if (kGeometryOnly.count(tag)) {
        noteSkipped("<" + tag + ">");
      } else {
        otherChild(c, "link '" + name + "'", {"inertial", "visual", "collision"});
      }
    }
  }

  /// A child element the scan has no rule for: a known unsupported feature or an unknown element
  /// (with a "did you mean": urdfdom would ignore it silently) is collected.
  void otherChild(const XMLElement* c, const std::string& owner, const std::vector<std::string>& expected) {
    const std::string tag = c->Value();
    if (kUnsupportedReason.count(tag)) unsupported(tag, "<" + tag + "> in " + owner, c);
    else unsupported("element", "<" + tag + "> in " + owner + didYouMean(tag, expected), c);
  }

  void scanInertial(const XMLElement* e, const std::string& link) {
    const std::string owner = "the inertial of link '" + link + "'";
    checkAttributes(e, {}, owner);
    bool hasMass = false, hasInertia = false;
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string tag = c->Value();
      if (tag == "origin") {
        scanOrigin(c, owner);
      } else if (tag == "mass") {
        checkAttributes(c, {"value"}, owner);
        requiredAttribute(c, "value");
        if (numbers(c, "value", 1)[0] < 0) fail(c, "mass must not be negative");
        hasMass = true;
      } else if (tag == "inertia") {
        const std::vector<std::string> six = {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"};
        checkAttributes(c, six, owner);
        for (const auto& a : six) {
          requiredAttribute(c, a.c_str());
          numbers(c, a.c_str(), 1);
        }
        hasInertia = true;
      } else {
        otherChild(c, owner, {"origin", "mass", "inertia"});
      }
    }
    if (!hasMass) fail(e, "the <inertial> of link '" + link + "' has no <mass>");
    if (!hasInertia) fail(e, "the <inertial> of link '" + link + "' has no <inertia>");
  }

  void scanOrigin(const XMLElement* e, const std::string& owner) {
    checkAttributes(e, {"xyz", "rpy"}, owner);
    checkNumbers(e, {{"xyz", 3}, {"rpy", 3}});
  }

  void scanJoint(const XMLElement* e) {
    const std::string name = requiredAttribute(e, "name");
    const std::string type = requiredAttribute(e, "type");
    checkAttributes(e, {"name", "type"}, "joint '" + name + "'");
    if (joints_.count(name)) fail(e, "duplicate joint name '" + name + "' (first at line " +
                                         std::to_string(joints_.at(name).element->GetLineNum()) + ")");
    const std::vector<std::string> types = {"revolute", "continuous", "prismatic", "fixed", "floating", "planar"};
    if (std::find(types.begin(), types.end(), type) == types.end())
      fail(e, "unknown joint type '" + type + "' of joint '" + name + "'; URDF joint types are " +
                  joinNames(types) + didYouMean(type, types));
    ScannedJoint& j = joints_[name];
    j.element = e;
    j.type = type;
    jointOrder_.push_back(name);
    const std::string owner = "joint '" + name + "'";
    for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
      const std::string tag = c->Value();
      if (tag == "origin") {
        scanOrigin(c, owner);
      } else if (tag == "parent" || tag == "child") {
        checkAttributes(c, {"link"}, owner);
        (tag == "parent" ? j.parent : j.child) = requiredAttribute(c, "link");
        (tag == "parent" ? j.parentElement : j.childElement) = c;
      } else if (tag == "axis") {
        checkAttributes(c, {"xyz"}, owner);
        requiredAttribute(c, "xyz");
        const auto a = numbers(c, "xyz", 3);
        // A fixed or floating joint has no axis; files often write 0 0 0 there.
        if (a[0] == 0 && a[1] == 0 && a[2] == 0 && type != "fixed" && type != "floating")
          fail(c, "the axis of " + type + " joint '" + name + "' is zero");
        j.axisElement = c;
      } else if (tag == "limit") {
        checkAttributes(c, {"lower", "upper", "effort", "velocity"}, owner);
        checkNumbers(c, {{"lower", 1}, {"upper", 1}, {"effort", 1}, {"velocity", 1}});
        // urdfdom requires both (as the URDF specification does).
        requiredAttribute(c, "effort");
        requiredAttribute(c, "velocity");
        if (numbers(c, "effort", 1)[0] < 0) fail(c, "the effort limit of joint '" + name + "' is negative");
        if (c->Attribute("lower") && c->Attribute("upper") &&
            numbers(c, "lower", 1)[0] > numbers(c, "upper", 1)[0])
          fail(c, "joint '" + name + "': lower limit is larger than upper limit");
        j.limitElement = c;
      } else if (tag == "dynamics") {
        checkAttributes(c, {"damping", "friction"}, owner);
        checkNumbers(c, {{"damping", 1}, {"friction", 1}});
        const bool none = (!c->Attribute("damping") || numbers(c, "damping", 1)[0] == 0) &&
                          (!c->Attribute("friction") || numbers(c, "friction", 1)[0] == 0);
        if (none) noteSkipped("<dynamics> with zero damping and friction");
        else unsupported("dynamics", "<dynamics> with damping or friction in " + owner, c);
      } else {
        otherChild(c, owner, {"origin", "parent", "child", "axis", "limit", "dynamics"});
      }
    }
    if (!j.parentElement) fail(e, "joint '" + name + "' has no <parent link=...>");
    if (!j.childElement) fail(e, "joint '" + name + "' has no <child link=...>");
    if ((type == "revolute" || type == "prismatic") && !j.limitElement)
      fail(e, type + " joint '" + name + "' has no <limit> (URDF requires one with effort and velocity)");
  }

  /// Every unsupported feature in one error, at the first one's line.
  void reportUnsupported() const {
    if (unsupported_.empty()) return;
    std::vector<std::string> order;
    std::map<std::string, std::vector<const Unsupported*>> byTag;
    for (const auto& u : unsupported_) {
      if (!byTag.count(u.tag)) order.push_back(u.tag);
      byTag[u.tag].push_back(&u);
    }
    std::string message = "unsupported URDF features (the dynamics would differ without them): ";
    for (size_t k = 0; k < order.size(); ++k) {
      const auto& list = byTag.at(order[k]);
      if (k) message += "; ";
      const auto reason = kUnsupportedReason.find(order[k]);
      if (reason != kUnsupportedReason.end()) message += reason->second + ": ";
      const size_t shown = std::min<size_t>(list.size(), 4);
      for (size_t i = 0; i < shown; ++i)
        message += (i ? ", " : "") + list[i]->what + " (line " + std::to_string(list[i]->line) + ")";
      if (list.size() > shown) message += " and " + std::to_string(list.size() - shown) + " more";
    }
    message += " [" + std::to_string(unsupported_.size()) + " in all]";
    throw InputError(file_, unsupported_.front().line, "", message);
  }

  /// Links named by joints exist; each link is the child of at most one joint; exactly one root.
  void checkTree() {
    std::map<std::string, std::string> parentJointOf;
    for (const auto& name : jointOrder_) {
      const ScannedJoint& j = joints_.at(name);
      for (const auto* side : {&j.parent, &j.child}) {
        if (!links_.count(*side))
          fail(side == &j.parent ? j.parentElement : j.childElement,
               "joint '" + name + "' names link '" + *side + "', which does not exist" +
                   didYouMean(*side, linkOrder_));
      }
      if (j.parent == j.child) fail(j.element, "joint '" + name + "' connects link '" + j.child + "' to itself");
      const auto [it, inserted] = parentJointOf.emplace(j.child, name);
      if (!inserted)
        fail(j.childElement, "link '" + j.child + "' is the child of both joint '" + it->second + "' and joint '" +
                                 name + "' (kinematic loops are not supported)");
    }
    std::vector<std::string> roots;
    for (const auto& name : linkOrder_)
      if (!parentJointOf.count(name)) roots.push_back(name);
    if (linkOrder_.empty()) throw InputError(file_, 0, "robot", "the robot has no links");
    if (roots.empty())
      fail(links_.at(linkOrder_.front()), "every link is some joint's child: the joints form a loop (no root link)");
    if (roots.size() > 1)
      fail(links_.at(roots[1]), "a URDF tree has one root link; links " + joinNames(roots) +
                                    " are no joint's child (is a joint missing?)");
    root_ = roots.front();
    // With one parent joint per link and one root, a joint the root does not reach hangs in a
    // loop of joints (urdfdom would link that loop's links by shared pointers and leak them).
    std::map<std::string, std::vector<std::string>> childLinks;
    for (const auto& name : jointOrder_) childLinks[joints_.at(name).parent].push_back(joints_.at(name).child);
    std::set<std::string> reached;
    std::vector<std::string> toVisit = {root_};
    while (!toVisit.empty()) {
      const std::string link = toVisit.back();
      toVisit.pop_back();
      if (reached.insert(link).second)
        for (const auto& child : childLinks[link]) toVisit.push_back(child);
    }
    for (const auto& name : jointOrder_)
      if (!reached.count(joints_.at(name).child))
        fail(joints_.at(name).element, "joint '" + name + "' is not connected to the root link '" + root_ +
                                           "': the joints above it form a loop (kinematic loops are not supported)");
  }

  // ---------- values (urdfdom) ----------
  void parseWithUrdfdom(const std::string& text) {
    std::lock_guard<std::mutex> lock(urdfdomMutex);
    CapturedConsole console;
    try {
      urdf_ = urdf::parseURDF(text);
    } catch (const std::exception& e) {
      console.errors.push_back(e.what());
      urdf_.reset();
    }
    if (urdf_) return;
    // urdfdom names the link or joint in brackets; point at its line when it does.
    std::string message = console.errors.empty() ? "urdfdom could not parse the file" : console.errors.back();
    int line = 0;
    for (const auto& error : console.errors)
      for (const auto* names : {&jointOrder_, &linkOrder_})
        for (const auto& name : *names)
          if (!line && error.find("[" + name + "]") != std::string::npos)
            line = (names == &jointOrder_ ? joints_.at(name).element : links_.at(name))->GetLineNum();
    throw InputError(file_, line, "", "urdfdom rejected the file: " + message);
  }

  // ---------- the description ----------
  std::string bodyOf(const std::string& link) const { return link == root_ ? kGroundName : link; }

  /// The description: bodies and markers from the links, joints in file order, then the
  /// summary of what was skipped.
  void build() {
    buildBodies();
    std::vector<std::string> passive;
    int velocityLimits = 0;
    for (const auto& name : jointOrder_) d_.joints.push_back(buildJoint(name, passive, velocityLimits));
    if (velocityLimits) noteSkipped("velocity limits (not enforced) of " + std::to_string(velocityLimits) + " joints");
    if (!passive.empty()) noteSkipped("actuators of joints without an effort limit (they are passive): " + joinNames(passive));
    for (const auto& what : skippedOrder_) {
      const int n = skippedCounts_.at(what);
      d_.skipped.push_back(n > 1 ? what + " (x" + std::to_string(n) + ")" : what);
    }
  }

  /// One body per link but the root (which is ground), and a marker at every link's origin.
  void buildBodies() {
    for (const auto& name : linkOrder_) {
      if (name == kGroundName && name != root_)
        fail(links_.at(name), "a link other than the root cannot be named 'ground' (spacetime's name for the fixed frame)");
      const urdf::LinkConstSharedPtr link = urdf_->getLink(name);
      if (!link) fail(links_.at(name), "internal error: urdfdom has no link '" + name + "'");
      MarkerDescription marker;
      marker.info.name = name;
      marker.info.body = bodyOf(name);
      marker.where = locationOf(links_.at(name));
      d_.markers.push_back(marker);
      if (name == root_) {
        if (link->inertial && link->inertial->mass > 0)
          noteSkipped("the inertial of root link '" + name + "' (it is fixed to ground)");
        continue;
      }
      BodyDescription b;
      b.name = name;
      b.where = locationOf(links_.at(name));
      if (const auto& in = link->inertial) {
        b.mass = in->mass;
        b.massCenter = toEigen(in->origin.position);
        Eigen::Matrix3d I;
        I << in->ixx, in->ixy, in->ixz, in->ixy, in->iyy, in->iyz, in->ixz, in->iyz, in->izz;
        const Eigen::Matrix3d R = toEigen(in->origin.rotation);
        if (!R.isIdentity(0)) I = R * I * R.transpose();
        b.inertia << I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2);
      }
      d_.bodies.push_back(b);
    }
  }

  /// A joint's type and frames (the joint's axis turned onto the type's own axis); returns its
  /// coordinates' names.
  std::vector<std::string> jointTypeAndFrames(const ScannedJoint& s, const urdf::Joint& joint,
                                              const std::string& name, JointDescription& jd) const {
    const Eigen::Vector3d p = toEigen(joint.parent_to_joint_origin_transform.position);
    const Eigen::Matrix3d R = toEigen(joint.parent_to_joint_origin_transform.rotation);
    const Eigen::Vector3d axis = toEigen(joint.axis).normalized();
    const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), z = Eigen::Vector3d::UnitZ();
    Eigen::Matrix3d R_axis = Eigen::Matrix3d::Identity();
    std::vector<std::string> coordinateNames = {name};
    if (s.type == "revolute" || s.type == "continuous") {
      jd.type = JointType::Pin;
      R_axis = rotationTaking(z, axis, x);
    } else if (s.type == "prismatic") {
      jd.type = JointType::Slider;
      R_axis = rotationTaking(x, axis, z);
    } else if (s.type == "planar") {
      jd.type = JointType::Planar;
      R_axis = rotationTaking(z, axis, x);
      coordinateNames = {name + "_rz", name + "_tx", name + "_ty"};
    } else if (s.type == "floating") {
      // URDF gives no convention (and ignores the axis); ours is OpenSim's FreeJoint's with
      // q' = u (JointType::Free), in the joint frame J.
      jd.type = JointType::Free;
      coordinateNames = {name + "_rx", name + "_ry", name + "_rz", name + "_tx", name + "_ty", name + "_tz"};
    } else {
      jd.type = JointType::Weld;
      coordinateNames.clear();
    }
    jd.parent = BodyFrame{bodyOf(s.parent), p, R * R_axis};
    jd.child = BodyFrame{bodyOf(s.child), Eigen::Vector3d::Zero(), R_axis};
    return coordinateNames;
  }

  /// A joint's position range and effort limit from its <limit>, counting velocity limits.
  void readLimits(const ScannedJoint& s, const urdf::Joint& joint, const std::string& name, JointType type,
                  double& lower, double& upper, double& effort, int& velocityLimits) {
    const XMLElement* limit = s.limitElement;
    if (limit && joint.limits) {
      effort = joint.limits->effort;
      if (type != JointType::Weld) ++velocityLimits;
      const bool hasRange = limit->Attribute("lower") || limit->Attribute("upper");
      if (s.type == "revolute" || s.type == "prismatic") {
        if (limit->Attribute("lower")) lower = joint.limits->lower;
        if (limit->Attribute("upper")) upper = joint.limits->upper;
      } else if (hasRange && s.type == "continuous") {
        noteSkipped("position limits of continuous joints (they have none)");
      } else if (hasRange && (s.type == "planar" || s.type == "floating")) {
        fail(limit, s.type + " joint '" + name + "': position limits are not defined for " + s.type + " joints");
      }
      if (type == JointType::Weld && effort > 0) noteSkipped("effort limits of fixed joints");
    }
    if (lower > upper) fail(limit, "joint '" + name + "': lower limit is larger than upper limit");
  }

  /// One joint's description: type, frames, and its coordinates with their range and actuator
  /// (effort limit); joints without an effort limit are added to `passive`.
  JointDescription buildJoint(const std::string& name, std::vector<std::string>& passive, int& velocityLimits) {
    const ScannedJoint& s = joints_.at(name);
    const urdf::JointConstSharedPtr joint = urdf_->getJoint(name);
    if (!joint) fail(s.element, "internal error: urdfdom has no joint '" + name + "'");
    JointDescription jd;
    jd.name = name;
    jd.where = locationOf(s.element);
    const std::vector<std::string> coordinateNames = jointTypeAndFrames(s, *joint, name, jd);
    double lower = -kInf, upper = kInf, effort = 0;
    readLimits(s, *joint, name, jd.type, lower, upper, effort, velocityLimits);
    const bool actuated = jd.type != JointType::Weld && effort > 0;
    if (jd.type != JointType::Weld && !actuated) passive.push_back(name);
    for (size_t i = 0; i < coordinateNames.size(); ++i) {
      CoordinateInfo c;
      c.name = coordinateNames[i];
      c.joint = name;
      c.path = "/jointset/" + name + "/" + c.name;
      // Only revolute and prismatic joints have a range (the others are unbounded above).
      if (jd.type == JointType::Pin || jd.type == JointType::Slider) {
        c.rangeMin = lower;
        c.rangeMax = upper;
      }
      c.defaultValue = std::min(std::max(0.0, c.rangeMin), c.rangeMax);
      c.rotational = isRotationalCoordinate(jd.type, static_cast<int>(i));
      if (actuated) {
        c.actuated = true;
        c.actuator = c.name + "_actuator";
        c.optimalForce = 1;
        c.minControl = -effort;
        c.maxControl = effort;
      }
      for (const auto& j : d_.joints)
        for (const auto& other : j.coordinates)
          if (other.name == c.name) fail(s.element, "coordinate name '" + c.name + "' is used twice");
      jd.coordinates.push_back(c);
    }
    return jd;
  }

  std::string file_;
  ModelDescription d_;
  std::map<std::string, const XMLElement*> links_;
  std::vector<std::string> linkOrder_;
  std::map<std::string, ScannedJoint> joints_;
  std::vector<std::string> jointOrder_;
  std::vector<Unsupported> unsupported_;
  std::string root_;
  urdf::ModelInterfaceSharedPtr urdf_;
  std::map<std::string, int> skippedCounts_;
  std::vector<std::string> skippedOrder_;
};

}  // namespace

ModelDescription readUrdf(const std::string& path) { return UrdfFileReader(path).read(); }

}  // namespace spacetime
