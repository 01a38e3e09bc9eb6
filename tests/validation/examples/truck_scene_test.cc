// scenes/truck.yaml (the paper's flexible-chassis truck, first slice): the tires carry the whole
// weight once the truck has settled on its suspension, before and after the ground under the right
// front wheel rises, and the rise loads the diagonal it lifts (right front + left rear) against the
// other (docs/flexible.md; scenes/README.md states what is invented).
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "solver/integrate/simulate.h"
#include "solver/spec/load_scene.h"
#include "tests/support/paths.h"

namespace gimbal {
namespace {

int column(const Model& m, const std::string& name) {
  // outputs are scalar named measures here, in the scene's order
  for (size_t k = 0; k < m.outputs.size(); ++k)
    if (m.outputs[k].name == name) return static_cast<int>(k);
  ADD_FAILURE() << "no output " << name;
  return 0;
}

TEST(TruckScene, TiresCarryTheWeightAndTheRampLoadsItsDiagonal) {
  const Model m = load_scene((test::scenes_dir() / "truck.yaml").string());
  double weight = 0;  // the driven road pad ("ramp") is not carried by the tires
  for (const Body& b : m.bodies)
    if (b.name != "ramp") weight += b.mass * 9.81;
  FrameRecorder rec;
  const SimulationResult r = simulate(m, {}, &rec);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.dof, 20);  // 8 bodies x 6 + 10 modes − 38 joint equations
  const int fl = column(m, "tire_fl_load"), fr = column(m, "tire_fr_load");
  const int rl = column(m, "tire_rl_load"), rr = column(m, "tire_rr_load");
  auto total = [&](const FrameData& f) { return f.outputs[fl] + f.outputs[fr] + f.outputs[rl] + f.outputs[rr]; };
  const FrameData& before = rec.frames[static_cast<size_t>(std::lround(0.95 * 30))];
  const FrameData& after = rec.frames.back();  // t = 8 s, 4 s after the rise
  // Settling from the free lengths leaves 1.4 % of the weight in motion at 0.93 s and 0.1 % at 8 s
  // (the sprung mass still bouncing slowly).
  EXPECT_NEAR(total(before), weight, 0.02 * weight);
  EXPECT_NEAR(total(after), weight, 0.005 * weight);
  // Raising one corner warps the truck: the lifted diagonal (FR, RL) gains load on the rear
  // axle, where the stiffer rear suspension and the chassis twist put most of it.
  EXPECT_GT(after.outputs[rl] - before.outputs[rl], 0.05 * weight);
  EXPECT_LT(after.outputs[rr] - before.outputs[rr], -0.05 * weight);
}

}  // namespace
}  // namespace gimbal
