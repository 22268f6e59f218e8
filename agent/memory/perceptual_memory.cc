#include "agent/memory/perceptual_memory.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "agent/memory/json_check.h"

namespace irl::agent::memory {

const char* AffordanceMethodName(AffordanceMethod m) {
  switch (m) {
    case AffordanceMethod::kCnn:
      return "cnn";
    case AffordanceMethod::kDemonstratedPoint:
      return "demonstrated_point";
  }
  return "demonstrated_point";
}

std::optional<AffordanceMethod> AffordanceMethodFromName(const std::string& name) {
  if (name == "cnn") return AffordanceMethod::kCnn;
  if (name == "demonstrated_point") return AffordanceMethod::kDemonstratedPoint;
  return std::nullopt;
}
namespace jc = json_check;
using nlohmann::json;

namespace {
constexpr char kB64[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
}  // namespace

std::string Base64Encode(const std::string& bytes) {
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 3; ++k) v = (v << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k) out += k <= n ? kB64[(v >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

std::string Base64Decode(const std::string& text) {
  if (text.size() % 4 != 0) throw std::invalid_argument("base64 length is not a multiple of 4");
  std::string out;
  out.reserve(text.size() / 4 * 3);
  for (std::size_t i = 0; i < text.size(); i += 4) {
    std::uint32_t v = 0;
    int pad = 0;
    for (std::size_t k = 0; k < 4; ++k) {
      const char c = text[i + k];
      int d = 0;
      if (c == '=') {
        if (i + 4 != text.size() || k < 2) throw std::invalid_argument("misplaced base64 padding");
        ++pad;
      } else {
        if (pad) throw std::invalid_argument("misplaced base64 padding");
        const char* p = std::strchr(kB64, c);
        if (!p || c == 0) throw std::invalid_argument("character outside the base64 alphabet");
        d = static_cast<int>(p - kB64);
      }
      v = (v << 6) | static_cast<std::uint32_t>(d);
    }
    for (int k = 0; k < 3 - pad; ++k) out += static_cast<char>((v >> (16 - 8 * k)) & 0xff);
  }
  return out;
}

std::optional<Eigen::Vector2d> AffordanceModel::GraspPoint_O() const {
  Eigen::Vector2d sum(0, 0);
  int n = 0;
  for (const AffordanceDemo& d : demos) {
    if (!d.authorised) continue;
    sum += d.midpoint_O;
    ++n;
  }
  if (n == 0) return std::nullopt;
  return Eigen::Vector2d(sum / n);
}

void PerceptualMemory::LearnAppearance(const std::string& object, const knowledge::ObjectAppearance& a) {
  appearances_[object] = a;
}

const knowledge::ObjectAppearance* PerceptualMemory::Appearance(const std::string& object) const {
  const auto it = appearances_.find(object);
  return it == appearances_.end() ? nullptr : &it->second;
}

void PerceptualMemory::SetAffordance(const std::string& human_key, const std::string& object,
                                     AffordanceModel model) {
  shares_.erase({human_key, object});
  affordances_[{human_key, object}] = std::move(model);
}

void PerceptualMemory::ShareAffordance(const std::string& human_key, const std::string& object,
                                       const std::string& owner_key) {
  if (owner_key == human_key || !affordances_.count({owner_key, object})) {
    throw std::logic_error("PerceptualMemory::ShareAffordance: " + owner_key + " has no own model of " + object +
                           " to share with " + human_key);
  }
  affordances_.erase({human_key, object});
  shares_[{human_key, object}] = owner_key;
}

void PerceptualMemory::ForgetAffordance(const std::string& human_key, const std::string& object) {
  affordances_.erase({human_key, object});
  shares_.erase({human_key, object});
  // Whoever used that model has no preference of the object any more either.
  for (auto it = shares_.begin(); it != shares_.end();) {
    it = it->first.second == object && it->second == human_key ? shares_.erase(it) : std::next(it);
  }
}

void PerceptualMemory::ForgetObject(const std::string& object) {
  appearances_.erase(object);
  for (auto it = affordances_.begin(); it != affordances_.end();) {
    it = it->first.second == object ? affordances_.erase(it) : std::next(it);
  }
  for (auto it = shares_.begin(); it != shares_.end();) {
    it = it->first.second == object ? shares_.erase(it) : std::next(it);
  }
}

const AffordanceModel* PerceptualMemory::Affordance(const std::string& human_key,
                                                    const std::string& object) const {
  auto it = affordances_.find({human_key, object});
  if (it == affordances_.end()) {
    const std::string* owner = SharedFrom(human_key, object);
    if (!owner) return nullptr;
    it = affordances_.find({*owner, object});
  }
  return it == affordances_.end() ? nullptr : &it->second;
}

const std::string* PerceptualMemory::SharedFrom(const std::string& human_key, const std::string& object) const {
  const auto it = shares_.find({human_key, object});
  return it == shares_.end() ? nullptr : &it->second;
}

namespace {
json Vec(const Eigen::VectorXd& v) {
  json a = json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

Eigen::VectorXd ReadVec(const json& j, const std::string& key, int n, const std::string& p) {
  const json& a = jc::Array(jc::Member(j, key, p), jc::Child(p, key));
  if (static_cast<int>(a.size()) != n) jc::Fail(jc::Child(p, key), "expected " + std::to_string(n) + " numbers");
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) {
    if (!a[i].is_number() || !std::isfinite(a[i].get<double>())) {
      jc::Fail(jc::Item(jc::Child(p, key), i), "expected a finite number");
    }
    v[i] = a[i].get<double>();
  }
  return v;
}
}  // namespace

json PerceptualMemory::ToJson() const {
  json objects = json::object();
  for (const auto& [name, a] : appearances_) {
    objects[name] = {{"mean_rgb", {a.mean_rgb[0], a.mean_rgb[1], a.mean_rgb[2]}}, {"height_m", a.height_m},
                     {"length_m", a.length_m}, {"width_m", a.width_m}};
  }
  json affordances = json::array();
  for (const auto& [key, m] : affordances_) {
    json demos = json::array();
    for (const AffordanceDemo& d : m.demos) {
      demos.push_back({{"authorised", d.authorised}, {"thumb_B", Vec(d.thumb_B)}, {"index_B", Vec(d.index_B)},
                       {"midpoint_O", Vec(d.midpoint_O)}, {"height_m", d.height_m},
                       {"closing_O", d.closing_O}, {"time_s", d.time_s}});
      if (d.axis_closing_rad) demos.back()["axis_closing_rad"] = *d.axis_closing_rad;
      if (d.axis_position) demos.back()["axis_position"] = *d.axis_position;
    }
    json a = {{"human", key.first}, {"object", key.second}, {"method", AffordanceMethodName(m.method)},
              {"demos", demos}, {"learned_from", m.learned_from},
              {"weights_base64", Base64Encode(m.weights)}};
    // The dataset and trust networks only when there are any (a state without trust decisions
    // keeps its earlier form).
    const auto put = [&](const char* k, const std::vector<std::string>& v) {
      if (v.empty()) return;
      json arr = json::array();
      for (const std::string& b : v) arr.push_back(Base64Encode(b));
      a[k] = arr;
    };
    put("examples_base64", m.examples);
    put("failed_grasps_base64", m.failed_grasps);
    put("held_grasps_base64", m.held_grasps);
    put("trust_nets_base64", m.trust_nets);
    affordances.push_back(a);
  }
  json out = {{"objects", objects}, {"affordances", affordances}};
  // Only when a person uses another's model (a state without reuse keeps its earlier form).
  if (!shares_.empty()) {
    json shared = json::array();
    for (const auto& [key, owner] : shares_) shared.push_back({{"human", key.first}, {"object", key.second}, {"uses", owner}});
    out["shared_affordances"] = shared;
  }
  return out;
}

PerceptualMemory PerceptualMemory::FromJson(const json& j) {
  jc::Keys(j, {"objects", "affordances", "shared_affordances"}, "");
  PerceptualMemory m;
  const json& objects = jc::Object(jc::Member(j, "objects", ""), "objects");
  for (auto it = objects.begin(); it != objects.end(); ++it) {
    const std::string p = jc::Child("objects", it.key());
    jc::Keys(*it, {"mean_rgb", "height_m", "length_m", "width_m"}, p);
    knowledge::ObjectAppearance a;
    const Eigen::VectorXd rgb = ReadVec(*it, "mean_rgb", 3, p);
    for (int c = 0; c < 3; ++c) a.mean_rgb[c] = rgb[c];
    a.height_m = jc::Number(*it, "height_m", p);
    a.length_m = jc::Number(*it, "length_m", p);
    a.width_m = jc::Number(*it, "width_m", p);
    m.appearances_[it.key()] = a;
  }
  const json& affs = jc::Array(jc::Member(j, "affordances", ""), "affordances");
  for (std::size_t i = 0; i < affs.size(); ++i) {
    const std::string p = jc::Item("affordances", i);
    jc::Keys(affs[i], {"human", "object", "method", "demos", "learned_from", "weights_base64", "examples_base64",
                       "failed_grasps_base64", "held_grasps_base64", "trust_nets_base64"}, p);
    AffordanceModel model;
    const std::string human = jc::String(affs[i], "human", p);
    const std::string object = jc::String(affs[i], "object", p);
    const std::optional<AffordanceMethod> method = AffordanceMethodFromName(jc::String(affs[i], "method", p));
    if (!method) jc::Fail(jc::Child(p, "method"), "expected \"cnn\" or \"demonstrated_point\"");
    model.method = *method;
    try {
      model.weights = Base64Decode(jc::String(affs[i], "weights_base64", p));
    } catch (const std::invalid_argument& e) {
      jc::Fail(jc::Child(p, "weights_base64"), e.what());
    }
    if (model.method == AffordanceMethod::kCnn && model.weights.empty()) jc::Fail(jc::Child(p, "weights_base64"), "a cnn model needs its weights");
    model.learned_from = jc::String(affs[i], "learned_from", p);
    const auto get = [&](const char* k, std::vector<std::string>* v) {
      if (!affs[i].contains(k)) return;
      const std::string q = jc::Child(p, k);
      const json& arr = jc::Array(jc::Member(affs[i], k, p), q);
      for (std::size_t e = 0; e < arr.size(); ++e) {
        const std::string r = jc::Item(q, e);
        if (!arr[e].is_string()) jc::Fail(r, "expected a base64 string");
        try {
          v->push_back(Base64Decode(arr[e].get<std::string>()));
        } catch (const std::invalid_argument& ex) {
          jc::Fail(r, ex.what());
        }
      }
    };
    get("examples_base64", &model.examples);
    get("failed_grasps_base64", &model.failed_grasps);
    get("held_grasps_base64", &model.held_grasps);
    get("trust_nets_base64", &model.trust_nets);
    if (model.method != AffordanceMethod::kCnn && !(model.examples.empty() && model.trust_nets.empty() && model.failed_grasps.empty() &&
                                                     model.held_grasps.empty()))
      jc::Fail(p, "only a cnn model has a dataset and trust networks");
    const json& demos = jc::Array(jc::Member(affs[i], "demos", p), jc::Child(p, "demos"));
    for (std::size_t k = 0; k < demos.size(); ++k) {
      const std::string q = jc::Item(jc::Child(p, "demos"), k);
      jc::Keys(demos[k], {"authorised", "thumb_B", "index_B", "midpoint_O", "height_m", "closing_O", "time_s", "axis_closing_rad", "axis_position"}, q);
      AffordanceDemo d;
      d.authorised = jc::Boolean(demos[k], "authorised", q);
      d.thumb_B = ReadVec(demos[k], "thumb_B", 3, q);
      d.index_B = ReadVec(demos[k], "index_B", 3, q);
      d.midpoint_O = ReadVec(demos[k], "midpoint_O", 2, q);
      d.height_m = jc::Number(demos[k], "height_m", q);
      d.closing_O = jc::Number(demos[k], "closing_O", q);
      d.time_s = jc::Number(demos[k], "time_s", q);
      if (demos[k].contains("axis_closing_rad")) d.axis_closing_rad = jc::Number(demos[k], "axis_closing_rad", q);
      if (demos[k].contains("axis_position")) d.axis_position = jc::Number(demos[k], "axis_position", q);
      model.demos.push_back(d);
    }
    if (!model.GraspPoint_O()) jc::Fail(jc::Child(p, "demos"), "expected at least one authorised demonstration");
    if (m.affordances_.count({human, object})) jc::Fail(p, "duplicate (human, object) pair");
    m.affordances_[{human, object}] = model;
  }
  if (j.contains("shared_affordances")) {
    const json& shared = jc::Array(jc::Member(j, "shared_affordances", ""), "shared_affordances");
    for (std::size_t i = 0; i < shared.size(); ++i) {
      const std::string p = jc::Item("shared_affordances", i);
      jc::Keys(shared[i], {"human", "object", "uses"}, p);
      const std::string human = jc::String(shared[i], "human", p);
      const std::string object = jc::String(shared[i], "object", p);
      const std::string owner = jc::String(shared[i], "uses", p);
      if (m.affordances_.count({human, object})) jc::Fail(p, "the person has an own model of the object");
      if (m.shares_.count({human, object})) jc::Fail(p, "duplicate (human, object) pair");
      if (owner == human || !m.affordances_.count({owner, object})) {
        jc::Fail(jc::Child(p, "uses"), "no model of " + object + " of " + owner + " in affordances");
      }
      m.shares_[{human, object}] = owner;
    }
  }
  return m;
}

}  // namespace irl::agent::memory
