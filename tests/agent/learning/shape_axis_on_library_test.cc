// The major axis's end cue (ShapeAxis::end_contrast, agent/learning/shape_axis.h) on rendered wrist
// frames of every library object: the part the cue calls the heavier end must be the same
// physical part at every pose (yaws every 20 deg at two positions on the table), or the position
// of a demonstrated pinch along the part would not carry over to a new pose. Ground truth (test
// only): the crop centroid of the object's first part, from the wrist pixels whose depth changes
// when that part's geom is moved out of view.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <tuple>
#include <vector>

#include "agent/learning/shape_axis.h"
#include "runner/input/object_library.h"
#include "sim/state_edit.h"
#include "sim/world_spec.h"
#include "tests/agent/perception/rendered_cell.h"

namespace irl::agent::learning {
namespace {

using perception::testing::RenderedCell;

// A symmetric object: its ends cannot be told apart and the cue may say either.
bool Symmetric(const std::string& model) { return model == "nut"; }

TEST(ShapeAxisOnLibrary, TheHeavierEndIsTheSamePartAtEveryPose) {
  const runner::ObjectLibrary lib(irl::test_support::AssetsDir() + "/objects");
  const std::vector<std::string> models = lib.ModelNames();
  std::vector<std::tuple<std::string, double, double, double>> objects;
  for (std::size_t i = 0; i < models.size(); ++i) objects.emplace_back(models[i], 3.0 + i, 3.0, 0.0);
  RenderedCell c(objects);
  c.Park(sim::kThumbMarkerBody);
  c.Park(sim::kIndexMarkerBody);
  const int w = c.world->image_width(), h = c.world->image_height();
  ShapeOptions so;
  so.table_z_B = c.ToB(Eigen::Vector3d(0, 0, sim::kTableTopZ)).z();
  for (std::size_t o = 0; o < models.size(); ++o) {
    if (Symmetric(models[o])) continue;
    const sim::ObjectIds& ids = c.world->objects()[o];
    int poses = 0, heavier = 0, lighter = 0;  // the first part at the cue's heavier end, or not
    for (const auto& [dx, dy] : {std::pair{-0.06, 0.05}, std::pair{0.07, -0.04}})
      for (double yaw = 0; yaw < 360; yaw += 20) {
        for (std::size_t k = 0; k < models.size(); ++k) {  // the others out of view
          const Eigen::Vector3d p(sim::kWorkspaceCentreX + (k == o ? dx : 3.0 + k), k == o ? dy : 3.0, sim::kTableTopZ);
          sim::PlaceObject(*c.world, *c.state, static_cast<int>(k), sim::YawPose(p, k == o ? yaw * M_PI / 180 : 0));
        }
        sim::RefreshKinematics(*c.world, *c.state);
        const io::RgbdFrame frame = c.Wrist();
        const ShapeImage shape = ShapeFromDepth(frame, c.X_BC, so);
        const ShapeAxis axis = MajorAxis(shape);
        ASSERT_TRUE(axis.valid) << models[o];
        c.state->data()->geom_xpos[3 * ids.part_geoms[0] + 2] -= 5.0;
        const io::RgbdFrame without = c.Wrist();
        sim::RefreshKinematics(*c.world, *c.state);
        Eigen::Vector2d sum(0, 0);
        double count = 0;
        for (int v = 0; v < h; ++v)
          for (int u = 0; u < w; ++u) {
            const std::size_t i = static_cast<std::size_t>(v) * w + u;
            if (frame.depth[i] == without.depth[i]) continue;
            sum += shape.ImageToCrop(u + 0.5, v + 0.5);
            count += 1;
          }
        ASSERT_GT(count, 0) << models[o] << "/" << ids.part_names[0] << " unseen at yaw " << yaw;
        ++poses;
        const double u = AxialPosition(axis, sum / count);
        (u > 0 ? heavier : lighter) += 1;
      }
    std::printf("%-14s %-8s at the heavier end at %d of %d poses\n", models[o].c_str(), ids.part_names[0].c_str(),
                heavier, poses);
    EXPECT_TRUE(heavier == poses || lighter == poses)
        << models[o] << ": its " << ids.part_names[0] << " is at the heavier end at " << heavier << " of " << poses
        << " poses";
  }
}

}  // namespace
}  // namespace irl::agent::learning
