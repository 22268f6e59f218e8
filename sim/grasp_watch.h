// The grasp watch: ground truth gathered while a grasp is under way, for metrics only (never
// handed to the agent). The episode loop's task kinds and the grasp trials use it: which
// parts of which object each finger pad touched, how far every object rose since the grasp
// started, and whether an object is held (the one definition of "held", DESIGN.md §6).
//
// The caller starts the watch (Start): a grasp trial at its start; a pick-by-part episode on the
// tick the scripted operator gives the instruction; an interaction episode on every tick the
// arm is commanded to hold the observation pose, so that the rise of a grasp counts from the
// last tick before the arm leaves that pose for it. Not on the tick the gripper's close
// command first appears (io::ArmCommand::gripper_closing rising from 0), nor on the arm's
// first step away: the objects move in between, and every object_rise_m of result.json
// would change.
// Frames: W = MuJoCo world, +z up. Metres.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "sim/ground_truth.h"
#include "sim/io/types.h"
#include "sim/world.h"

namespace irl::sim {

// The rise of an object since the grasp started that counts as lifted, m: half the 5 cm lift
// of the agent's grasp (agent/motion/grasp_executor.h), so a held object that slips a little
// still counts and one left on the table (rise ~0) does not.
inline constexpr double kHeldMinRiseM = 0.025;

// Held: the object rose at least kHeldMinRiseM since the grasp started and a finger pad
// touches it now.
bool IsHeld(double rise_m, bool touched_by_pad);

// Orders pad contacts by (pad, object, part).
struct PadContactLess {
  bool operator()(const PadContact& a, const PadContact& b) const;
};

class GraspWatch {
 public:
  // Starts watching now: each object's height now (xpos z, after RefreshKinematics or a step)
  // is the reference of its rise; the contacts seen so far are forgotten.
  void Start(const World& world, const SimState& state);

  // Adds the pad contacts of the state's contact list (after a step) while the watch is active.
  void RecordContacts(const World& world, const SimState& state);

  // Ends the watch (the agent judged its grasp); what it saw stays readable until the next start.
  void Stop() { active_ = false; }
  bool active() const { return active_; }
  bool started() const { return !start_z_.empty(); }

  // How far object `object` (index into World::objects()) rose since the start, m: its height
  // now minus its height at the start (0 m if the watch never started).
  double Rise(const World& world, const SimState& state, int object) const;
  // Whether object `object` is held now (IsHeld of Rise and the state's pad contacts).
  bool Held(const World& world, const SimState& state, int object) const;

  // Every pad-part contact seen since the start, sorted and unique.
  const std::set<PadContact, PadContactLess>& contacts() const { return contacts_; }
  // The parts of object `object` any pad touched since the start.
  std::set<std::string> PartsTouched(int object) const;
  // The parts touched per object (index order; objects no pad touched are absent).
  std::map<int, std::set<std::string>> PartsByObject() const;

 private:
  bool active_ = false;
  std::vector<double> start_z_;    // per object, m (W); empty until the first start
  std::set<PadContact, PadContactLess> contacts_;
};

}  // namespace irl::sim
