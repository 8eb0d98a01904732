#include "app/world/lag_model_adapter.hpp"

#include <Eigen/Geometry>

#include "app/core/errors.hpp"

namespace rh1 {
namespace {

Eigen::Isometry3d pose(const double* pos, const double* quat) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() =
      Eigen::Quaterniond(quat[0], quat[1], quat[2], quat[3]).normalized().toRotationMatrix();
  X.translation() = Eigen::Vector3d(pos[0], pos[1], pos[2]);
  return X;
}

lag::SpatialInertia inertiaOf(const mjModel* m, int b) {
  lag::SpatialInertia I;
  I.mass = m->body_mass[b];
  I.p_LC = Eigen::Vector3d(m->body_ipos + 3 * b);
  // MuJoCo keeps the principal moments and the principal axes' orientation
  const double* q = m->body_iquat + 4 * b;
  const Eigen::Matrix3d R =
      Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized().toRotationMatrix();
  I.I_C = R * Eigen::Vector3d(m->body_inertia + 3 * b).asDiagonal() * R.transpose();
  return I;
}

const char* nameOf(const mjModel* m, mjtObj type, int id) {
  const char* n = mj_id2name(m, type, id);
  return n ? n : "";
}

}  // namespace

LagModel buildLagModel(const mjModel* m, const std::string& file, const std::string& root_name) {
  const int root = mj_name2id(m, mjOBJ_BODY, root_name.c_str());
  if (root < 0) throw InputError(file, "the model has no body '" + root_name + "'");
  if (m->body_parentid[root] != 0)
    throw InputError(file, "body '" + root_name + "' must be a child of the world");

  // the base: free joint (floating) or none (welded where the model puts it)
  const int root_jnt = m->body_jntnum[root];
  const bool floating = root_jnt == 1 && m->jnt_type[m->body_jntadr[root]] == mjJNT_FREE;
  if (root_jnt > 1 || (root_jnt == 1 && !floating))
    throw InputError(file, "body '" + root_name + "' needs a free joint or no joint");
  LagModel out{lag::KinematicTree(root_name, inertiaOf(m, root), floating,
                                  pose(m->body_pos + 3 * root, m->body_quat + 4 * root)),
               {root},
               {},
               {},
               {},
               -1,
               -1};
  if (floating) {
    out.base_qpos_adr = m->jnt_qposadr[m->body_jntadr[root]];
    out.base_dof_adr = m->jnt_dofadr[m->body_jntadr[root]];
  }
  out.tree.gravity_W = Eigen::Vector3d(m->opt.gravity[0], m->opt.gravity[1], m->opt.gravity[2]);

  // bodies come parents first in an mjModel, and dofs in body order
  std::vector<int> lag_of(static_cast<size_t>(m->nbody), -1);
  std::vector<Eigen::Isometry3d> M_BL(static_cast<size_t>(m->nbody), Eigen::Isometry3d::Identity());
  lag_of[static_cast<size_t>(root)] = 0;
  for (int b = root + 1; b < m->nbody; ++b) {
    const int parent = lag_of[static_cast<size_t>(m->body_parentid[b])];
    if (parent < 0) continue;  // not part of the robot
    const std::string name = nameOf(m, mjOBJ_BODY, b);
    M_BL[static_cast<size_t>(b)] = M_BL[static_cast<size_t>(m->body_parentid[b])] *
                                   pose(m->body_pos + 3 * b, m->body_quat + 4 * b);
    const Eigen::Isometry3d& X = M_BL[static_cast<size_t>(b)];
    const int body = out.tree.addBody(name, parent, X, inertiaOf(m, b));
    lag_of[static_cast<size_t>(b)] = body;
    out.mj_body.push_back(b);

    if (m->body_jntnum[b] == 0) continue;
    const int j = m->body_jntadr[b];
    const std::string jname = nameOf(m, mjOBJ_JOINT, j);
    if (m->body_jntnum[b] > 1 || m->jnt_type[j] != mjJNT_HINGE)
      throw InputError(file, "body '" + name + "': lag handles one hinge per body");
    if (m->qpos0[m->jnt_qposadr[j]] != 0.0)
      throw InputError(file, "joint '" + jname + "': a reference angle (ref) is not supported");
    const int dof = m->jnt_dofadr[j];
    const bool limited = m->jnt_limited[j];
    out.tree.addRevoluteJoint(
        body, jname, X.linear() * Eigen::Vector3d(m->jnt_axis + 3 * j),
        X * Eigen::Vector3d(m->jnt_pos + 3 * j), m->dof_armature[dof], m->dof_damping[dof],
        limited ? m->jnt_range[2 * j] : -std::numeric_limits<double>::infinity(),
        limited ? m->jnt_range[2 * j + 1] : std::numeric_limits<double>::infinity());
    out.qpos_adr.push_back(m->jnt_qposadr[j]);
    out.dof_adr.push_back(dof);
  }
  for (int s = 0; s < m->nsite; ++s) {
    const int body = lag_of[static_cast<size_t>(m->site_bodyid[s])];
    if (body < 0) continue;
    out.tree.addSite(nameOf(m, mjOBJ_SITE, s), body,
                     pose(m->site_pos + 3 * s, m->site_quat + 4 * s));
    out.mj_site.push_back(s);
  }
  return out;
}

lag::Configuration lagConfiguration(const LagModel& model, const double* qpos) {
  lag::Configuration c;
  if (model.base_qpos_adr >= 0)
    c.X_WB = pose(qpos + model.base_qpos_adr, qpos + model.base_qpos_adr + 3);
  c.q.resize(static_cast<Eigen::Index>(model.qpos_adr.size()));
  for (size_t j = 0; j < model.qpos_adr.size(); ++j)
    c.q[static_cast<Eigen::Index>(j)] = qpos[model.qpos_adr[j]];
  return c;
}

Eigen::VectorXd lagVelocity(const LagModel& model, const double* qvel) {
  Eigen::VectorXd v(model.tree.nv());
  if (model.base_dof_adr >= 0)
    for (int k = 0; k < 6; ++k) v[k] = qvel[model.base_dof_adr + k];
  for (size_t j = 0; j < model.dof_adr.size(); ++j)
    v[model.tree.dof(static_cast<int>(j))] = qvel[model.dof_adr[j]];
  return v;
}

void writeQpos(const LagModel& model, const lag::Configuration& config, double* qpos) {
  if (model.base_qpos_adr >= 0) {
    const Eigen::Quaterniond q(config.X_WB.linear());
    double* p = qpos + model.base_qpos_adr;
    for (int k = 0; k < 3; ++k) p[k] = config.X_WB.translation()[k];
    p[3] = q.w();
    p[4] = q.x();
    p[5] = q.y();
    p[6] = q.z();
  }
  for (size_t j = 0; j < model.qpos_adr.size(); ++j)
    qpos[model.qpos_adr[j]] = config.q[static_cast<Eigen::Index>(j)];
}

lag::JointLimits lagJointLimits(const LagModel& model, const RobotModel& robot) {
  const int n = model.tree.numJoints();
  lag::JointLimits l;
  l.lo.resize(n);
  l.hi.resize(n);
  l.max_speed.resize(n);
  l.nominal_torque.resize(n);
  for (int j = 0; j < n; ++j) {
    const std::string& name = model.tree.joint(j).name;
    const int r = robot.jointIndex(name);
    if (r < 0) throw InputError("", "lag joint '" + name + "' is not one of the robot's");
    const JointInfo& info = robot.joints[static_cast<size_t>(r)];
    l.names.push_back(name);
    l.lo[j] = info.range_lo;
    l.hi[j] = info.range_hi;
    l.max_speed[j] = info.max_speed;
    l.nominal_torque[j] = info.nominal_torque;
  }
  return l;
}

lag::SoleRectangle soleRectangle(const mjModel* m, const RobotModel& robot,
                                 const std::string& file) {
  const int g = robot.sole_geoms[0], s = robot.sole_sites[0];
  if (m->geom_type[g] != mjGEOM_BOX || m->geom_bodyid[g] != m->site_bodyid[s])
    throw InputError(file, "the sole geom must be a box on the sole site's body");
  const Eigen::Isometry3d X_LS = pose(m->site_pos + 3 * s, m->site_quat + 4 * s);
  const Eigen::Isometry3d X_LG = pose(m->geom_pos + 3 * g, m->geom_quat + 4 * g);
  const Eigen::Isometry3d X_SG = X_LS.inverse() * X_LG;
  if (!X_SG.linear().isIdentity(1e-9))
    throw InputError(file, "the sole geom's axes must be the sole site's");
  lag::SoleRectangle r;
  r.half_length_m = m->geom_size[3 * g];
  r.half_width_m = m->geom_size[3 * g + 1];
  r.offset_m = X_SG.translation().head<2>();
  return r;
}

}  // namespace rh1
