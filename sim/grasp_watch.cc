#include "sim/grasp_watch.h"

#include <tuple>

namespace irl::sim {

bool IsHeld(double rise_m, bool touched_by_pad) { return rise_m >= kHeldMinRiseM && touched_by_pad; }

bool PadContactLess::operator()(const PadContact& a, const PadContact& b) const {
  return std::tie(a.pad, a.object, a.part) < std::tie(b.pad, b.object, b.part);
}

void GraspWatch::Start(const World& world, const SimState& state) {
  active_ = true;
  contacts_.clear();
  start_z_.clear();
  for (const ObjectIds& o : world.objects()) start_z_.push_back(state.data()->xpos[3 * o.body + 2]);
}

void GraspWatch::RecordContacts(const World& world, const SimState& state) {
  if (!active_) return;
  for (const PadContact& c : PadContacts(world, state)) contacts_.insert(c);
}

double GraspWatch::Rise(const World& world, const SimState& state, int object) const {
  const double z = state.data()->xpos[3 * world.objects()[object].body + 2];
  return z - (started() ? start_z_[object] : 0.0);
}

bool GraspWatch::Held(const World& world, const SimState& state, int object) const {
  bool touched = false;
  for (const PadContact& c : PadContacts(world, state)) touched = touched || c.object == object;
  return IsHeld(Rise(world, state, object), touched);
}

std::set<std::string> GraspWatch::PartsTouched(int object) const {
  std::set<std::string> parts;
  for (const PadContact& c : contacts_) {
    if (c.object == object) parts.insert(c.part);
  }
  return parts;
}

std::map<int, std::set<std::string>> GraspWatch::PartsByObject() const {
  std::map<int, std::set<std::string>> parts;
  for (const PadContact& c : contacts_) parts[c.object].insert(c.part);
  return parts;
}

}  // namespace irl::sim
