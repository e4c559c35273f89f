// The small humanoid's URDF, assembled from its links and joints.
#include "hnav/coverage/humanoid_urdf.hpp"

#include <sstream>

namespace hnav::coverage {
namespace {

/// A link with a mass (kg) at `com` (m, link frame) and a small diagonal inertia.
void link(std::ostringstream& out, const std::string& name, double mass, const std::string& com) {
  out << "  <link name=\"" << name << "\">\n";
  if (mass > 0) {
    out << "    <inertial><origin xyz=\"" << com << "\" rpy=\"0 0 0\"/><mass value=\"" << mass
        << "\"/><inertia ixx=\"1e-4\" ixy=\"0\" ixz=\"0\" iyy=\"1e-4\" iyz=\"0\" izz=\"1e-4\"/></inertial>\n";
  }
  out << "  </link>\n";
}

/// A revolute joint (limits in rad, effort N·m, velocity rad/s) or, with an empty axis, a fixed one.
struct Joint {
  std::string name, parent, child, xyz = "0 0 0", rpy = "0 0 0", axis;
  double lower = 0, upper = 0, effort = 0, velocity = 0;
  std::string mimic;
};

void joint(std::ostringstream& out, const Joint& j) {
  out << "  <joint name=\"" << j.name << "\" type=\"" << (j.axis.empty() ? "fixed" : "revolute") << "\">\n"
      << "    <parent link=\"" << j.parent << "\"/><child link=\"" << j.child << "\"/>\n"
      << "    <origin xyz=\"" << j.xyz << "\" rpy=\"" << j.rpy << "\"/>\n";
  if (!j.axis.empty()) {
    out << "    <axis xyz=\"" << j.axis << "\"/>\n    <limit lower=\"" << j.lower << "\" upper=\"" << j.upper
        << "\" effort=\"" << j.effort << "\" velocity=\"" << j.velocity << "\"/>\n";
  }
  if (!j.mimic.empty()) out << "    <mimic joint=\"" << j.mimic << "\" multiplier=\"1\" offset=\"0\"/>\n";
  out << "  </joint>\n";
}

}  // namespace

std::string smallHumanoidUrdf() {
  std::ostringstream out;
  out << "<?xml version=\"1.0\"?>\n<robot name=\"small_humanoid\">\n";
  // A massless root (KDL ignores a root link's inertia); the torso carries the arms' mass (the robot has none).
  link(out, "base_link", 0, "");
  link(out, "torso", 2.2, "-0.004 0 0.06");
  joint(out, {"base_link_fixedjoint", "base_link", "torso", "0 0 0", "0 0 0", "", 0, 0, 0, 0, ""});
  link(out, "Neck", 0.078, "0 0 -0.025");
  link(out, "Head", 0.605, "0 0 0.058");
  link(out, "CameraTop_frame", 0, "");
  link(out, "CameraTop_optical_frame", 0, "");
  joint(out, {"HeadYaw", "torso", "Neck", "0 0 0.1265", "0 0 0", "0 0 1", -2.08567, 2.08567, 1.547, 8.26, ""});
  joint(out, {"HeadPitch", "Neck", "Head", "0 0 0", "0 0 0", "0 1 0", -0.671952, 0.514872, 1.532, 7.19, ""});
  joint(out, {"CameraTop_sensor_fixedjoint", "Head", "CameraTop_frame", "0.05871 0 0.06364", "0 0.0209435 0", "",
              0, 0, 0, 0, ""});
  joint(out, {"CameraTop_optical_frame_fixedjoint", "CameraTop_frame", "CameraTop_optical_frame", "0 0 0",
              "-1.57079632679 0 -1.57079632679", "", 0, 0, 0, 0, ""});
  for (const bool left : {true, false}) {
    const std::string p = left ? "L" : "R", s = left ? "l" : "r";
    link(out, p + "Pelvis", 0.07, "-0.008 0 0.027");
    link(out, p + "Hip", 0.14, "-0.016 0 -0.0004");
    link(out, p + "Thigh", 0.39, "0.0014 0 -0.054");
    link(out, p + "Tibia", 0.29, "0.0022 0 -0.049");
    link(out, p + "AnklePitch", 0.134, "0.0014 0 0.0064");
    link(out, s + "_ankle", 0.17, "0.025 0 -0.032");
    link(out, s + "_sole", 0, "");
    joint(out, {p + "HipYawPitch", "torso", p + "Pelvis", left ? "0 0.05 -0.085" : "0 -0.05 -0.085", "0 0 0",
                left ? "0 0.707106 -0.707106" : "0 0.707106 0.707106", -1.14529, 0.740718, 3.348, 4.16,
                left ? "" : "LHipYawPitch"});
    joint(out, {p + "HipRoll", p + "Pelvis", p + "Hip", "0 0 0", "0 0 0", "1 0 0", left ? -0.379472 : -0.79046,
                left ? 0.79046 : 0.379472, 3.348, 4.16, ""});
    joint(out, {p + "HipPitch", p + "Hip", p + "Thigh", "0 0 0", "0 0 0", "0 1 0", -1.53589, 0.48398, 3.023, 6.40, ""});
    joint(out, {p + "KneePitch", p + "Thigh", p + "Tibia", "0 0 -0.1", "0 0 0", "0 1 0", -0.0923279, 2.11255, 3.023,
                6.40, ""});
    joint(out, {p + "AnklePitch", p + "Tibia", p + "AnklePitch", "0 0 -0.1029", "0 0 0", "0 1 0", -1.18944, 0.922581,
                3.023, 6.40, ""});
    joint(out, {p + "AnkleRoll", p + "AnklePitch", s + "_ankle", "0 0 0", "0 0 0", "1 0 0",
                left ? -0.397761 : -0.769001, left ? 0.769001 : 0.397761, 3.348, 4.16, ""});
    joint(out, {s + "_sole_joint", s + "_ankle", s + "_sole", "0 0 -0.04519", "0 0 0", "", 0, 0, 0, 0, ""});
  }
  out << "</robot>\n";
  return out.str();
}

}  // namespace hnav::coverage
