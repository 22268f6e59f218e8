// Perceptual memory (thesis 3.2.5): recognisers of learned objects (appearance features
// from one pointing demonstration) and per-(person, object) grasp-affordance models.
//
// Affordance models: "cnn", the network of agent/learning/ (thesis 4.3) trained on the
// person's demonstrations; or "demonstrated_point", a simpler stand-in kept for comparison
// (scenario "agent": {"affordance": "demonstrated_point"}): it keeps the demonstrated grasp
// point in the object's own frame (along / across its oriented major axis, from its
// centroid) and re-applies it to the object where it lies now.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "agent/knowledge/object_appearance.h"

namespace irl::agent::memory {

// One fingertip demonstration on an object: the thumb and index markers in B (m) at the
// time of the demonstration, and their midpoint in the object frame O (x along the
// oriented major axis, y across, origin at the centroid; m). The fingertips pinch the part
// the way the jaws should: the line thumb -> index is the closing direction.
struct AffordanceDemo {
  bool authorised = true;  // false: a prohibited area
  Eigen::Vector3d thumb_B{0, 0, 0};
  Eigen::Vector3d index_B{0, 0, 0};
  Eigen::Vector2d midpoint_O{0, 0};
  double height_m = 0.0;   // midpoint height above the table, m
  double closing_O = 0.0;  // direction thumb -> index about z, in O (rad): the jaws' closing line
  double time_s = 0.0;
  // The closing line relative to the object's major axis in the agent's crop
  // (learning::PinchOnShapeAxis, rad), set when the lesson's network is trained; none for a
  // prohibited gesture or a stand-in model.
  std::optional<double> axis_closing_rad;
  // Where along that axis it was (learning::PinchOnShapeAxis, -1 .. 1 towards the heavier end),
  // set with axis_closing_rad.
  std::optional<double> axis_position;
};

// How a grasp preference is learned, named "cnn" and "demonstrated_point" in files.
enum class AffordanceMethod {
  kCnn,                // the affordance network of agent/learning/ trained on the demonstrations
  kDemonstratedPoint,  // the stand-in described above
};
const char* AffordanceMethodName(AffordanceMethod m);
// The method of a name; none for any other string.
std::optional<AffordanceMethod> AffordanceMethodFromName(const std::string& name);

struct AffordanceModel {
  AffordanceMethod method = AffordanceMethod::kDemonstratedPoint;
  std::vector<AffordanceDemo> demos;
  std::string weights;  // kCnn: learning::AffordanceModel::Save() bytes (base64 in JSON)
  // The agent's dataset for this model (empty unless the agent decides with a trust
  // method), as learning/example_codec.h bytes: the (I, L) example of every demonstration, and
  // the shapes I of executed grasps it sensed failing, and of those it sensed holding (labels
  // all 0). Base64 in JSON.
  std::vector<std::string> examples;
  std::vector<std::string> failed_grasps;
  std::vector<std::string> held_grasps;
  // The trust networks (learning::TrustNet::Save() bytes): gamma = 1, then gamma = 100 when
  // the method is the weighted ensemble. Base64 in JSON.
  std::vector<std::string> trust_nets;
  // The grasp the model gives in O: the mean of the authorised midpoints.
  std::optional<Eigen::Vector2d> GraspPoint_O() const;
  std::string learned_from;
};

std::string Base64Encode(const std::string& bytes);
// Throws std::invalid_argument on a character outside the alphabet or bad padding.
std::string Base64Decode(const std::string& text);

class PerceptualMemory {
 public:
  void LearnAppearance(const std::string& object, const knowledge::ObjectAppearance& a);
  const knowledge::ObjectAppearance* Appearance(const std::string& object) const;
  const std::map<std::string, knowledge::ObjectAppearance>& appearances() const { return appearances_; }

  // A person's own model (it replaces their use of another's, below).
  void SetAffordance(const std::string& human_key, const std::string& object, AffordanceModel model);
  // Preference reuse (thesis 7.3.4: "it can just point to this preference without relearning"):
  // human_key uses owner_key's own model of the object from now on, and follows it when the owner's
  // model is refined; human_key's own model of it, if any, is dropped. Throws std::logic_error when
  // owner_key has no own model of the object or is human_key.
  void ShareAffordance(const std::string& human_key, const std::string& object, const std::string& owner_key);
  // The person's model: their own, else the one of the person they share with; null if neither.
  const AffordanceModel* Affordance(const std::string& human_key, const std::string& object) const;
  // Whose own model human_key uses for the object when it is another's; null otherwise.
  const std::string* SharedFrom(const std::string& human_key, const std::string& object) const;
  // Withdraws what was learned under an object word: its appearance and everyone's grasp of it
  // (own models and uses of another's).
  void ForgetObject(const std::string& object);
  // Withdraws a person's preference of the object: their own model or their use of another's;
  // those who used their model lose it too.
  void ForgetAffordance(const std::string& human_key, const std::string& object);
  // Own models only (each trained network once).
  const std::map<std::pair<std::string, std::string>, AffordanceModel>& affordances() const {
    return affordances_;
  }
  // (human, object) -> the owner whose model they use.
  const std::map<std::pair<std::string, std::string>, std::string>& shares() const { return shares_; }

  nlohmann::json ToJson() const;
  // Throws io::JsonInputError (sim/io/json_path.h: key path, what is wrong) on a malformed document.
  static PerceptualMemory FromJson(const nlohmann::json& j);

 private:
  std::map<std::string, knowledge::ObjectAppearance> appearances_;
  std::map<std::pair<std::string, std::string>, AffordanceModel> affordances_;
  std::map<std::pair<std::string, std::string>, std::string> shares_;
};

}  // namespace irl::agent::memory
