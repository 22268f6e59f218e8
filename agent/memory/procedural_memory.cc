#include "agent/memory/procedural_memory.h"

#include <functional>
#include <set>

#include "agent/memory/json_check.h"

namespace irl::agent::memory {
namespace jc = json_check;
using nlohmann::json;

void ProceduralMemory::Add(SkillRecord record) {
  const std::string name = record.name;
  skills_[name] = std::move(record);
}

const SkillRecord* ProceduralMemory::Find(const std::string& name) const {
  const auto it = skills_.find(name);
  return it == skills_.end() ? nullptr : &it->second;
}

SkillRecord* ProceduralMemory::FindMutable(const std::string& name) {
  const auto it = skills_.find(name);
  return it == skills_.end() ? nullptr : &it->second;
}

json ProceduralMemory::ToJson() const {
  json out = json::array();
  for (const auto& [name, s] : skills_) {
    json steps = json::array();
    for (const auto& st : s.steps) steps.push_back({{"skill", st.skill}, {"args", st.args}});
    out.push_back({{"name", s.name}, {"params", s.params}, {"prior", s.prior}, {"steps", steps},
                   {"tree", s.tree}, {"learned_from", s.learned_from}});
  }
  return out;
}

namespace {
std::vector<std::string> Strings(const json& a, const std::string& p) {
  jc::Array(a, p);
  std::vector<std::string> out;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!a[i].is_string()) jc::Fail(jc::Item(p, i), "expected a string");
    out.push_back(a[i].get<std::string>());
  }
  return out;
}
}  // namespace

ProceduralMemory ProceduralMemory::FromJson(const json& j) {
  ProceduralMemory m;
  jc::Array(j, "");
  for (std::size_t i = 0; i < j.size(); ++i) {
    const std::string p = jc::Item("", i);
    jc::Keys(j[i], {"name", "params", "prior", "steps", "tree", "learned_from"}, p);
    SkillRecord s;
    s.name = jc::String(j[i], "name", p);
    if (s.name.empty()) jc::Fail(jc::Child(p, "name"), "expected a skill name");
    if (m.skills_.count(s.name)) jc::Fail(jc::Child(p, "name"), "duplicate skill \"" + s.name + "\"");
    s.params = Strings(jc::Member(j[i], "params", p), jc::Child(p, "params"));
    s.prior = jc::Boolean(j[i], "prior", p);
    const json& steps = jc::Array(jc::Member(j[i], "steps", p), jc::Child(p, "steps"));
    for (std::size_t k = 0; k < steps.size(); ++k) {
      const std::string q = jc::Item(jc::Child(p, "steps"), k);
      jc::Keys(steps[k], {"skill", "args"}, q);
      s.steps.push_back({jc::String(steps[k], "skill", q), Strings(jc::Member(steps[k], "args", q), jc::Child(q, "args"))});
    }
    s.tree = jc::Member(j[i], "tree", p);
    if (!s.tree.is_object() && !s.tree.is_null()) jc::Fail(jc::Child(p, "tree"), "expected a behaviour tree or null");
    s.learned_from = jc::String(j[i], "learned_from", p);
    m.skills_[s.name] = s;
  }
  // A procedure must not reach itself through its steps: its tree would expand forever.
  // (Steps naming a skill that is not here are the caller's to reject.)
  const std::function<bool(const std::string&, const std::string&, std::set<std::string>&)> reaches =
      [&](const std::string& from, const std::string& target, std::set<std::string>& seen) {
        if (from == target) return true;
        if (!seen.insert(from).second) return false;
        const SkillRecord* s = m.Find(from);
        if (!s) return false;
        for (const knowledge::SkillStep& st : s->steps) {
          if (reaches(st.skill, target, seen)) return true;
        }
        return false;
      };
  for (std::size_t i = 0; i < j.size(); ++i) {
    const SkillRecord& s = m.skills_.at(j[i]["name"].get<std::string>());
    for (std::size_t k = 0; k < s.steps.size(); ++k) {
      std::set<std::string> seen;
      if (reaches(s.steps[k].skill, s.name, seen)) {
        jc::Fail(jc::Child(jc::Item(jc::Child(jc::Item("", i), "steps"), k), "skill"),
                 "skill \"" + s.name + "\" calls itself through step \"" + s.steps[k].skill + "\"");
      }
    }
  }
  return m;
}

}  // namespace irl::agent::memory
