#include "app/walk/walk_setup.hpp"

#include <cmath>

#include "app/core/errors.hpp"
#include "app/world/mujoco_handles.hpp"
#include "app/world/terrain_probe.hpp"

namespace rh1 {
namespace {

lag::FootPose solePose(const mjData* d, int site) {
  lag::FootPose p;
  p.p_W = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * site);
  const double* R = d->site_xmat + 9 * site;
  p.rpy = Eigen::Vector3d(std::atan2(R[7], R[8]), std::asin(-R[6]), std::atan2(R[3], R[0]));
  return p;
}

}  // namespace

lag::GroundHeight terrainOf(const mjModel* m, const mjData* initial) {
  auto world = std::make_shared<DataPtr>(makeData(m));
  mj_copyData(world->get(), m, initial);
  auto probe = std::make_shared<const TerrainProbe>(m);
  return [world, probe](double x, double y) { return probe->height(world->get(), x, y); };
}

lag::GroundCeiling terrainCeilingOf(const mjModel* m) {
  auto probe = std::make_shared<const TerrainProbe>(m);
  return [probe](double x_min, double x_max, double y_min, double y_max) {
    return probe->ceiling(x_min, x_max, y_min, y_max);
  };
}

WalkSetup makeWalkSetup(const mjModel* m, const RobotModel& robot, const Scenario& s,
                        const mjData* initial, double plan_dt_s, const lag::GroundHeight& terrain) {
  WalkSetup w;
  w.terrain = terrain ? terrain : terrainOf(m, initial);
  w.terrain_ceiling = terrainCeilingOf(m);

  w.request.left0 = solePose(initial, robot.sole_sites[0]);
  w.request.right0 = solePose(initial, robot.sole_sites[1]);
  w.request.first_swing = s.walk->first;
  w.request.p_W_com0 =
      Eigen::Map<const Eigen::Vector3d>(initial->subtree_com + 3 * robot.root_body);
  w.steps = expandSteps(*s.walk);
  w.requested_steps = w.steps;
  w.follow_terrain = s.walk->terrain == TerrainMode::kFollow;
  w.sole.half_length_m = m->geom_size[3 * robot.sole_geoms[0]];
  w.sole.half_width_m = m->geom_size[3 * robot.sole_geoms[0] + 1];
  w.sole.support_point_x_m = s.gait.zmp_offset_x;
  w.sole.keep_zmp_from_edges = true;
  w.sole.edge_clearance_m = s.walk->edge_clearance;
  w.sole.riser_clearance_m = s.walk->riser_clearance;
  w.file = s.file;
  if (w.follow_terrain)
    followTerrain(w.steps, 0, w.request.left0, w.request.right0, w.request.first_swing, w.terrain,
                  w.sole, w.file);
  for (const auto& step : w.steps) w.request.steps.push_back(step.params);

  const double sole_z = 0.5 * (w.request.left0.p_W.z() + w.request.right0.p_W.z());
  w.params = gaitParams(s.gait, w.request.p_W_com0.z() - sole_z,
                        plan_dt_s > 0.0 ? plan_dt_s : m->opt.timestep,
                        m->geom_size[3 * robot.sole_geoms[0]]);
  w.whole_body.com_tolerance_m = 1e-9;
  return w;
}

std::unique_ptr<lag::TwoStagePlanner> makePlanner(const WalkSetup& setup, const Scenario& s,
                                                  const LagModel& lag_model) {
  std::optional<lag::WholeBodyModel> whole_body;
  if (s.gait.zmp_correction) {
    whole_body =
        lag::WholeBodyModel{&lag_model.tree, lag::WholeBodyLayout::fromTree(lag_model.tree),
                            setup.whole_body, lag::FootSites::fromTree(lag_model.tree)};
  }
  try {
    return std::make_unique<lag::TwoStagePlanner>(setup.params, setup.request, whole_body);
  } catch (const std::exception& e) {
    throw InputError(fileLine(s.file, s.gait.line),
                     std::string("the gait cannot be planned: ") + e.what());
  }
}

WalkSetup prepareWalk(const mjModel* m, const RobotModel& robot, const Scenario& s,
                      const mjData* initial, const LagModel& lag_model, double plan_dt_s,
                      const lag::GroundHeight& terrain) {
  WalkSetup setup = makeWalkSetup(m, robot, s, initial, plan_dt_s, terrain);
  setup.whole_body.q_nominal = lagConfiguration(lag_model, m->key_qpos + robot.home_key * m->nq).q;
  return setup;
}

}  // namespace rh1
