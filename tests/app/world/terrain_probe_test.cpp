// TerrainProbe against the mj_ray cast it replaces: the same height, bit for bit, on every
// kind of terrain the suite builds, on and off the terrain geoms, robot overhead included.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "app/scenario/scenario_parser.hpp"
#include "app/world/mujoco_handles.hpp"
#include "app/world/terrain_probe.hpp"
#include "app/world/world_builder.hpp"

namespace rh1 {
namespace {

const std::string kScenarios = std::string(RH1_SOURCE_DIR) + "/scenarios/";

// what the bench used to ask MuJoCo: a vertical ray seeing the terrain group only
double rayHeight(const mjModel* m, const mjData* d, double x, double y) {
  mjtByte groups[mjNGROUP] = {0};
  groups[kTerrainGroup] = 1;
  const mjtNum start[3] = {x, y, 100.0};
  const mjtNum down[3] = {0, 0, -1};
  int geom = -1;
  const mjtNum dist = mj_ray(m, d, start, down, groups, 1, -1, &geom);
  return dist < 0 ? 0.0 : 100.0 - dist;
}

class TerrainProbeTest : public ::testing::TestWithParam<std::string> {};

TEST_P(TerrainProbeTest, EqualsMujocoRayBitForBit) {
  const ModelPtr model = buildWorld(parseScenarioFile(kScenarios + GetParam()));
  const mjModel* m = model.get();
  const DataPtr data = makeData(m);
  mj_forward(m, data.get());
  const TerrainProbe probe(m);
  ASSERT_LT(probe.geoms().size(), static_cast<size_t>(m->ngeom));  // the robot is left out

  int off_floor = 0;
  // a 5 mm grid over the walking area, and the robot's feet and base right above
  for (double x = -1.0; x <= 4.5; x += 0.005) {
    for (double y = -1.5; y <= 1.5; y += 0.05) {
      const double h = probe.height(data.get(), x, y);
      ASSERT_EQ(h, rayHeight(m, data.get(), x, y)) << "at (" << x << ", " << y << ")";
      off_floor += h != 0.0;
    }
  }
  if (GetParam() != "flat_straight_0.7kmh.xml") {
    EXPECT_GT(off_floor, 100);  // the terrain was met
  }
}

// The ceiling over a rectangle is never below a height inside it, and it is tight: within a
// millimetre of the highest height met over level ground and over a slope's foot (a bound from
// a ramp's highest point would be centimetres above there).
TEST_P(TerrainProbeTest, CeilingIsAboveEveryHeightAndCloseToTheHighest) {
  const ModelPtr model = buildWorld(parseScenarioFile(kScenarios + GetParam()));
  const mjModel* m = model.get();
  const DataPtr data = makeData(m);
  mj_forward(m, data.get());
  const TerrainProbe probe(m);
  int tight = 0, rectangles = 0;
  for (double x0 = -0.5; x0 <= 4.0; x0 += 0.037) {
    for (double y0 = -0.6; y0 <= 0.6; y0 += 0.23) {
      const double x1 = x0 + 0.24, y1 = y0 + 0.14;  // a sole's bounds, about
      const double ceiling = probe.ceiling(x0, x1, y0, y1);
      double highest = 0.0;
      for (double x = x0; x <= x1 + 1e-12; x += 0.004)
        for (double y = y0; y <= y1 + 1e-12; y += 0.014) {
          const double h = probe.height(data.get(), x, y);
          ASSERT_LE(h, ceiling) << "at (" << x << ", " << y << ")";
          highest = std::max(highest, h);
        }
      ++rectangles;
      tight += ceiling - highest < 1e-3;
    }
  }
  // every kind of rectangle is tight but those across a riser's or a ramp's edge
  EXPECT_GT(tight, rectangles * 8 / 10) << tight << " of " << rectangles;
}

INSTANTIATE_TEST_SUITE_P(Terrains, TerrainProbeTest,
                         ::testing::Values("flat_straight_0.7kmh.xml", "ramp_up_10deg.xml",
                                           "ramp_down_5deg.xml", "stairs_up_10cm.xml",
                                           "stairs_down_6cm.xml", "course_mixed.xml"),
                         [](const ::testing::TestParamInfo<std::string>& file) {
                           std::string name = file.param.substr(0, file.param.size() - 4);
                           for (char& c : name) {
                             if (c == '.') c = '_';
                           }
                           return name;
                         });

}  // namespace
}  // namespace rh1
