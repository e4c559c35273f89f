// Robot model: urdfdom parses the file, kdl_parser turns it into a KDL tree, FK walks the links in tree order.
#include "hnav/coverage/robot_model.hpp"

#include "coverage/collision_fit.hpp"
#include "hnav/core/error.hpp"
#include "hnav/core/io.hpp"

#include <console_bridge/console.h>
#include <kdl/chain.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <deque>
#include <limits>
#include <map>

namespace hnav::coverage {

namespace {

Eigen::Isometry3d toEigen(const KDL::Frame& frame) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) pose.linear()(r, c) = frame.M(r, c);
    pose.translation()(r) = frame.p(r);
  }
  return pose;
}

KDL::Frame toKdl(const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d& m = pose.linear();
  const KDL::Rotation rotation(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2));
  return {rotation, KDL::Vector(pose.translation().x(), pose.translation().y(), pose.translation().z())};
}

}  // namespace

bool RobotModelOptions::isValid(std::string* why) const {
  return checkRange(fitted_radius, 0.0, 1.0, "fitted_radius", why, true);
}

struct RobotModel::Impl {
  std::string name;
  std::vector<LinkInfo> links;
  std::vector<JointInfo> joints;
  std::vector<KDL::Segment> segments;  ///< per link: the KDL segment from its parent (unused for the root)
  std::map<std::string, int> link_index, joint_index;
  KDL::Tree tree;
  std::vector<CollisionShape> shapes;
  std::vector<std::pair<int, int>> pairs;
  std::unique_ptr<detail::SelfCollision> collision;
};

RobotModel::RobotModel(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
RobotModel::RobotModel(RobotModel&&) noexcept = default;
RobotModel& RobotModel::operator=(RobotModel&&) noexcept = default;
RobotModel::~RobotModel() = default;

RobotModel RobotModel::load(const std::string& path, const RobotModelOptions& options) {
  const std::string xml = readFile(path, std::uintmax_t{1} << 28);
  return fromString(xml, path, options);
}

namespace {

/// Fills links and joints breadth-first from the URDF root; KDL segments come from the tree by name.
void readStructure(const urdf::ModelInterface& urdf, const std::string& source, RobotModel::Impl& m) {
  std::deque<std::pair<urdf::LinkConstSharedPtr, int>> queue{{urdf.getRoot(), -1}};
  while (!queue.empty()) {
    auto [link, parent] = queue.front();
    queue.pop_front();
    LinkInfo info;
    info.name = link->name;
    info.parent = parent;
    if (link->inertial) {
      info.mass = link->inertial->mass;
      const urdf::Vector3& p = link->inertial->origin.position;
      info.com = {p.x, p.y, p.z};
      if (!std::isfinite(info.mass) || info.mass < 0 || !info.com.allFinite()) {
        throw InputError(source, "link '" + link->name + "' has a negative or non-finite mass or inertial origin");
      }
    }
    const int index = static_cast<int>(m.links.size());
    const auto segment = m.tree.getSegment(link->name);
    if (segment == m.tree.getSegments().end()) {
      throw InputError(source, "link '" + link->name + "' is missing from the KDL tree");
    }
    m.segments.push_back(segment->second.segment);
    const urdf::JointConstSharedPtr& joint = link->parent_joint;
    if (joint && joint->type != urdf::Joint::FIXED) {
      if (joint->type == urdf::Joint::FLOATING || joint->type == urdf::Joint::PLANAR) {
        throw InputError(source, "joint '" + joint->name + "' is floating or planar, which is not supported");
      }
      JointInfo j;
      j.name = joint->name;
      j.parent_link = parent;
      j.child_link = index;
      j.axis = Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z);
      if (!(j.axis.norm() > 1e-12) || !j.axis.allFinite()) {
        throw InputError(source, "joint '" + joint->name + "' has a zero or non-finite axis");
      }
      j.axis.normalize();
      const double inf = std::numeric_limits<double>::infinity();
      j.lower = joint->type == urdf::Joint::CONTINUOUS ? -inf : (joint->limits ? joint->limits->lower : 0.0);
      j.upper = joint->type == urdf::Joint::CONTINUOUS ? inf : (joint->limits ? joint->limits->upper : 0.0);
      if (joint->limits) {
        j.velocity = joint->limits->velocity;
        j.effort = joint->limits->effort;
      }
      if (!(j.lower <= j.upper) || !(j.velocity >= 0) || !(j.effort >= 0)) {
        throw InputError(source, "joint '" + joint->name + "' needs lower <= upper and non-negative velocity/effort");
      }
      info.parent_joint = static_cast<int>(m.joints.size());
      m.joint_index[j.name] = info.parent_joint;
      m.joints.push_back(std::move(j));
    }
    m.link_index[info.name] = index;
    m.links.push_back(std::move(info));
    for (const urdf::LinkSharedPtr& child : link->child_links) queue.emplace_back(child, index);
  }
  // Mimic joints refer to joints by name; resolve once all are known.
  for (const JointInfo& j : m.joints) {
    const urdf::JointConstSharedPtr joint = urdf.getJoint(j.name);
    if (!joint->mimic) continue;
    const auto source_joint = m.joint_index.find(joint->mimic->joint_name);
    if (source_joint == m.joint_index.end() || m.joints[source_joint->second].mimic_of >= 0 ||
        joint->mimic->joint_name == j.name) {
      throw InputError(source, "joint '" + j.name + "' mimics '" + joint->mimic->joint_name +
                                   "', which is not an actuated movable joint");
    }
    JointInfo& mimic = m.joints[m.joint_index[j.name]];
    mimic.mimic_of = source_joint->second;
    mimic.mimic_multiplier = joint->mimic->multiplier;
    mimic.mimic_offset = joint->mimic->offset;
  }
}

/// Collects urdfdom's error messages: it logs some bad values (a mass of "nan") and goes on with a default.
class ErrorCollector : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_.empty()) first_ = text;
  }
  const std::string& first() const { return first_; }

 private:
  std::string first_;
};

/// Parses with urdfdom; throws InputError when it fails or reports any error.
urdf::ModelInterfaceSharedPtr parseUrdf(const std::string& xml, const std::string& source) {
  ErrorCollector errors;
  console_bridge::useOutputHandler(&errors);
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_ERROR);
  urdf::ModelInterfaceSharedPtr urdf = urdf::parseURDF(xml);
  console_bridge::restorePreviousOutputHandler();
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
  if (!errors.first().empty()) throw InputError(source, "urdfdom: " + errors.first());
  if (!urdf || !urdf->getRoot()) throw InputError(source, "not a valid URDF robot (urdfdom rejected it)");
  return urdf;
}

}  // namespace

RobotModel RobotModel::fromString(const std::string& xml, const std::string& source,
                                  const RobotModelOptions& options) {
  requireValid(options, "robot model options");
  if (xml.empty()) throw InputError(source, "file is empty");
  const urdf::ModelInterfaceSharedPtr urdf = parseUrdf(xml, source);
  auto impl = std::make_unique<Impl>();
  impl->name = urdf->getName();
  if (!kdl_parser::treeFromUrdfModel(*urdf, impl->tree)) {
    throw InputError(source, "kdl_parser could not build a kinematic tree from the URDF");
  }
  readStructure(*urdf, source, *impl);
  impl->shapes = detail::collisionShapes(*urdf, impl->links, impl->link_index, options.fitted_radius, source);
  RobotModel model(std::move(impl));
  model.impl_->collision = std::make_unique<detail::SelfCollision>(model.impl_->shapes);
  const std::vector<Eigen::Isometry3d> reference = model.linkPoses(model.zeroPosture());
  model.impl_->pairs = model.impl_->collision->checkedPairs(model.impl_->links, reference);
  return model;
}

const std::string& RobotModel::name() const { return impl_->name; }
const std::vector<LinkInfo>& RobotModel::links() const { return impl_->links; }
const std::vector<JointInfo>& RobotModel::joints() const { return impl_->joints; }
const std::vector<CollisionShape>& RobotModel::collisionShapes() const { return impl_->shapes; }
const std::vector<std::pair<int, int>>& RobotModel::selfCollisionPairs() const { return impl_->pairs; }

int RobotModel::linkIndex(const std::string& name) const {
  const auto it = impl_->link_index.find(name);
  return it == impl_->link_index.end() ? -1 : it->second;
}

int RobotModel::jointIndex(const std::string& name) const {
  const auto it = impl_->joint_index.find(name);
  return it == impl_->joint_index.end() ? -1 : it->second;
}

double RobotModel::totalMass() const {
  double mass = 0;
  for (const LinkInfo& link : impl_->links) mass += link.mass;
  return mass;
}

Eigen::VectorXd RobotModel::zeroPosture() const {
  Eigen::VectorXd q(impl_->joints.size());
  for (std::size_t i = 0; i < impl_->joints.size(); ++i) {
    q[static_cast<Eigen::Index>(i)] = std::clamp(0.0, impl_->joints[i].lower, impl_->joints[i].upper);
  }
  applyMimic(q);
  return q;
}

void RobotModel::applyMimic(Eigen::VectorXd& q) const {
  for (std::size_t i = 0; i < impl_->joints.size(); ++i) {
    const JointInfo& j = impl_->joints[i];
    if (j.mimic_of >= 0) q[static_cast<Eigen::Index>(i)] = j.mimic_multiplier * q[j.mimic_of] + j.mimic_offset;
  }
}

bool RobotModel::withinLimits(const Eigen::VectorXd& q, double slack) const {
  if (q.size() != static_cast<Eigen::Index>(impl_->joints.size())) return false;
  for (std::size_t i = 0; i < impl_->joints.size(); ++i) {
    const double v = q[static_cast<Eigen::Index>(i)];
    if (!std::isfinite(v) || v < impl_->joints[i].lower - slack || v > impl_->joints[i].upper + slack) return false;
  }
  return true;
}

std::vector<Eigen::Isometry3d> RobotModel::linkPoses(const Eigen::VectorXd& q, const Eigen::Isometry3d& root) const {
  if (q.size() != static_cast<Eigen::Index>(impl_->joints.size())) {
    throw InputError("posture", "has " + std::to_string(q.size()) + " values, the robot has " +
                                    std::to_string(impl_->joints.size()) + " movable joints");
  }
  std::vector<Eigen::Isometry3d> poses(impl_->links.size());
  for (std::size_t i = 0; i < impl_->links.size(); ++i) {
    const LinkInfo& link = impl_->links[i];
    if (link.parent < 0) {
      poses[i] = root;
      continue;
    }
    const double value = link.parent_joint >= 0 ? q[link.parent_joint] : 0.0;
    poses[i] = poses[static_cast<std::size_t>(link.parent)] * toEigen(impl_->segments[i].pose(value));
  }
  return poses;
}

Eigen::Vector3d RobotModel::centerOfMass(const std::vector<Eigen::Isometry3d>& poses) const {
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  double mass = 0;
  for (std::size_t i = 0; i < impl_->links.size(); ++i) {
    weighted += impl_->links[i].mass * (poses[i] * impl_->links[i].com);
    mass += impl_->links[i].mass;
  }
  return mass > 0 ? Eigen::Vector3d(weighted / mass) : Eigen::Vector3d::Zero();
}

double RobotModel::solveChainIk(const std::string& base, const std::string& tip, const Eigen::Isometry3d& target,
                                Eigen::VectorXd& q) const {
  const double inf = std::numeric_limits<double>::infinity();
  KDL::Chain chain;
  if (!impl_->tree.getChain(base, tip, chain)) return inf;
  // The chain's movable joints in order, found by their child segments' names.
  std::vector<int> indices;
  for (const KDL::Segment& segment : chain.segments) {
    if (segment.getJoint().getType() == KDL::Joint::None) continue;
    const int link = linkIndex(segment.getName());
    if (link < 0 || impl_->links[static_cast<std::size_t>(link)].parent_joint < 0) return inf;
    const int joint = impl_->links[static_cast<std::size_t>(link)].parent_joint;
    if (impl_->joints[static_cast<std::size_t>(joint)].mimic_of >= 0) return inf;
    indices.push_back(joint);
  }
  if (indices.empty()) return inf;
  KDL::ChainIkSolverPos_LMA solver(chain, 1e-10, 500);
  const KDL::Frame goal = toKdl(target);
  const auto n = static_cast<unsigned>(indices.size());
  // The seed first; a straight knee is singular, so then the middle of the joint ranges (finite ones).
  double best = inf;
  Eigen::VectorXd best_q = q;
  for (int attempt = 0; attempt < 2 && best > 1e-9; ++attempt) {
    KDL::JntArray seed(n), result(n);
    for (unsigned i = 0; i < n; ++i) {
      const JointInfo& joint = impl_->joints[static_cast<std::size_t>(indices[i])];
      const bool bounded = std::isfinite(joint.lower) && std::isfinite(joint.upper);
      seed(i) = attempt == 0 || !bounded ? q[indices[i]] : (joint.lower + joint.upper) / 2;
    }
    solver.CartToJnt(seed, goal, result);
    Eigen::VectorXd candidate = q;
    for (unsigned i = 0; i < n; ++i) candidate[indices[i]] = result(i);
    applyMimic(candidate);
    const std::vector<Eigen::Isometry3d> poses = linkPoses(candidate);
    const Eigen::Isometry3d reached = poses[static_cast<std::size_t>(linkIndex(base))].inverse() *
                                      poses[static_cast<std::size_t>(linkIndex(tip))];
    const double error = (reached.translation() - target.translation()).norm();
    if (error < best) best = error, best_q = candidate;
  }
  q = best_q;
  return best;
}

bool RobotModel::selfCollides(const Eigen::VectorXd& q, std::pair<int, int>* pair) const {
  return impl_->collision->collides(impl_->pairs, linkPoses(q), pair);
}

}  // namespace hnav::coverage
