#include "agent/cognition/skill_leaves.h"

#include <memory>
#include <stdexcept>
#include <utility>

#include "agent/bt/leaves.h"

namespace irl::agent::cognition {
using nlohmann::json;

namespace {

// The parameters of a leaf: only its type's keys, every value a string.
void CheckParameters(const json& params, const std::vector<std::string>& keys) {
  for (auto it = params.begin(); it != params.end(); ++it) {
    bool ok = false;
    for (const auto& k : keys) ok = ok || it.key() == k;
    if (!ok) throw bt::ParameterError(it.key(), "unknown parameter");
    if (!it->is_string()) throw bt::ParameterError(it.key(), "expected a string");
  }
}

std::string StringParam(const json& params, const char* key) {
  return params.contains(key) ? params[key].get<std::string>() : std::string();
}

// A condition leaf: Check asks the context; parameters are kept as given.
class SkillCondition : public bt::ConditionNode {
 public:
  SkillCondition(std::string name, json params, SkillContext& ctx)
      : ConditionNode(std::move(name)), params_(std::move(params)), ctx_(ctx) {
    if (!params_.is_object()) {
      throw std::invalid_argument("Condition '" + this->name() + "': parameters must be a JSON object");
    }
  }
  json parameters() const final { return params_; }

 protected:
  std::string Param(const char* key) const { return StringParam(params_, key); }

  const json params_;
  SkillContext& ctx_;
};

// An action leaf: Step(now_s, first) on every tick of a run, the context told when halted.
class SkillAction : public bt::ActionNode {
 public:
  SkillAction(std::string name, json params, SkillContext& ctx)
      : ActionNode(std::move(name)), params_(std::move(params)), ctx_(ctx) {
    if (!params_.is_object()) {
      throw std::invalid_argument("Action '" + this->name() + "': parameters must be a JSON object");
    }
  }
  json parameters() const final { return params_; }

 protected:
  virtual bt::Status Step(double now_s, bool first) = 0;
  bt::Status OnStart(double now_s) final { return Step(now_s, true); }
  bt::Status OnRunning(double now_s) final { return Step(now_s, false); }
  void OnHalted(double now_s) final { ctx_.HaltAction(type(), now_s); }
  std::string Param(const char* key) const { return StringParam(params_, key); }

  const json params_;
  SkillContext& ctx_;
};

// --- Conditions --------------------------------------------------------------------------------

class KnowsHumanLeaf final : public SkillCondition {
 public:
  using SkillCondition::SkillCondition;
  std::string type() const override { return "KnowsHuman"; }

 protected:
  bool Check(double) override { return ctx_.KnowsHuman(); }
};

class KnowsGoalLeaf final : public SkillCondition {
 public:
  using SkillCondition::SkillCondition;
  std::string type() const override { return "KnowsGoal"; }

 protected:
  bool Check(double) override { return ctx_.KnowsGoal(Param("task")); }
};

class KnowsObjectLeaf final : public SkillCondition {
 public:
  using SkillCondition::SkillCondition;
  std::string type() const override { return "KnowsObject"; }

 protected:
  bool Check(double) override { return ctx_.KnowsObject(Param("object")); }
};

class GoalHoldsLeaf final : public SkillCondition {
 public:
  using SkillCondition::SkillCondition;
  std::string type() const override { return "GoalHolds"; }

 protected:
  bool Check(double) override { return ctx_.GoalHolds(Param("goal")); }
};

class IsHoldingLeaf final : public SkillCondition {
 public:
  using SkillCondition::SkillCondition;
  std::string type() const override { return "IsHolding"; }

 protected:
  bool Check(double) override { return ctx_.IsHolding(Param("object")); }
};

class IsHoldingSomethingLeaf final : public SkillCondition {
 public:
  using SkillCondition::SkillCondition;
  std::string type() const override { return "IsHoldingSomething"; }

 protected:
  bool Check(double) override { return ctx_.IsHoldingSomething(); }
};

class SeesObjectLeaf final : public SkillCondition {
 public:
  using SkillCondition::SkillCondition;
  std::string type() const override { return "SeesObject"; }

 protected:
  bool Check(double) override { return ctx_.SeesObject(Param("object")); }
};

class IsHumanLeaf final : public SkillCondition {
 public:
  using SkillCondition::SkillCondition;
  std::string type() const override { return "IsHuman"; }

 protected:
  bool Check(double) override { return ctx_.IsHuman(Param("human")); }
};

class HasAffordanceLeaf final : public SkillCondition {
 public:
  using SkillCondition::SkillCondition;
  std::string type() const override { return "HasAffordance"; }

 protected:
  bool Check(double) override { return ctx_.HasAffordance(Param("human"), Param("object")); }
};

class DeliveredLeaf final : public SkillCondition {
 public:
  using SkillCondition::SkillCondition;
  std::string type() const override { return "Delivered"; }

 protected:
  bool Check(double) override { return ctx_.Delivered(Param("location")); }
};

class BinEmptyLeaf final : public SkillCondition {
 public:
  using SkillCondition::SkillCondition;
  std::string type() const override { return "BinEmpty"; }

 protected:
  bool Check(double) override { return ctx_.BinEmpty(Param("location")); }
};

// --- Actions -----------------------------------------------------------------------------------

class TrustsGraspLeaf final : public SkillAction {
 public:
  using SkillAction::SkillAction;
  std::string type() const override { return "TrustsGrasp"; }

 protected:
  bt::Status Step(double now_s, bool first) override {
    return ctx_.TrustsGrasp(Param("human"), Param("object"), now_s, first);
  }
};

class GraspLeaf final : public SkillAction {
 public:
  using SkillAction::SkillAction;
  std::string type() const override { return "Grasp"; }

 protected:
  bt::Status Step(double now_s, bool first) override {
    return ctx_.Grasp(Param("human"), Param("object"), now_s, first);
  }
};

class MoveToLeaf final : public SkillAction {
 public:
  using SkillAction::SkillAction;
  std::string type() const override { return "MoveTo"; }

 protected:
  bt::Status Step(double now_s, bool first) override { return ctx_.MoveTo(Param("location"), now_s, first); }
};

class OpenGripperLeaf final : public SkillAction {
 public:
  using SkillAction::SkillAction;
  std::string type() const override { return "OpenGripper"; }

 protected:
  bt::Status Step(double now_s, bool first) override { return ctx_.OpenGripper(now_s, first); }
};

class RetreatLeaf final : public SkillAction {
 public:
  using SkillAction::SkillAction;
  std::string type() const override { return "Retreat"; }

 protected:
  bt::Status Step(double now_s, bool first) override { return ctx_.Retreat(now_s, first); }
};

class ClearBinLeaf final : public SkillAction {
 public:
  using SkillAction::SkillAction;
  std::string type() const override { return "ClearBin"; }

 protected:
  bt::Status Step(double now_s, bool first) override { return ctx_.ClearBin(Param("location"), now_s, first); }
};

// --- The table -----------------------------------------------------------------------------------

using MakeLeaf = std::unique_ptr<bt::Node> (*)(const std::string& name, const json& params, SkillContext& ctx);

template <class L>
std::unique_ptr<bt::Node> Make(const std::string& name, const json& params, SkillContext& ctx) {
  return std::make_unique<L>(name, params, ctx);
}

struct LeafEntry {
  LeafType info;
  MakeLeaf make;
};

const std::vector<LeafEntry>& Table() {
  static const std::vector<LeafEntry> table = {
      {{"KnowsHuman", false, {"impasse"}}, &Make<KnowsHumanLeaf>},
      {{"KnowsGoal", false, {"task", "impasse"}}, &Make<KnowsGoalLeaf>},
      {{"KnowsObject", false, {"object", "impasse"}}, &Make<KnowsObjectLeaf>},
      {{"GoalHolds", false, {"goal", "task", "impasse"}}, &Make<GoalHoldsLeaf>},
      {{"IsHolding", false, {"object"}}, &Make<IsHoldingLeaf>},
      {{"IsHoldingSomething", false, {}}, &Make<IsHoldingSomethingLeaf>},
      {{"SeesObject", false, {"object"}}, &Make<SeesObjectLeaf>},
      {{"IsHuman", false, {"human"}}, &Make<IsHumanLeaf>},
      {{"HasAffordance", false, {"human", "object", "impasse"}}, &Make<HasAffordanceLeaf>},
      {{"Delivered", false, {"location"}}, &Make<DeliveredLeaf>},
      {{"TrustsGrasp", true, {"human", "object", "impasse"}}, &Make<TrustsGraspLeaf>},
      {{"Grasp", true, {"human", "object"}}, &Make<GraspLeaf>},
      {{"MoveTo", true, {"location"}}, &Make<MoveToLeaf>},
      {{"OpenGripper", true, {}}, &Make<OpenGripperLeaf>},
      {{"Retreat", true, {}}, &Make<RetreatLeaf>},
      {{"BinEmpty", false, {"location"}}, &Make<BinEmptyLeaf>},
      {{"ClearBin", true, {"location"}}, &Make<ClearBinLeaf>},
  };
  return table;
}

}  // namespace

const std::vector<LeafType>& LeafTypes() {
  static const std::vector<LeafType> types = [] {
    std::vector<LeafType> out;
    for (const LeafEntry& e : Table()) out.push_back(e.info);
    return out;
  }();
  return types;
}

void RegisterSkillLeaves(bt::NodeRegistry* registry, SkillContext& ctx) {
  for (const LeafEntry& e : Table()) {
    const std::vector<std::string> keys = e.info.keys;
    const MakeLeaf make = e.make;
    registry->Register(e.info.type, [&ctx, keys, make](const std::string& name, const json& params) {
      CheckParameters(params, keys);
      return make(name, params, ctx);
    });
  }
}

}  // namespace irl::agent::cognition
