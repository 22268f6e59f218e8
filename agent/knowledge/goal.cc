#include "agent/knowledge/goal.h"

#include <cctype>

namespace irl::agent::knowledge {
namespace {

std::string Trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

bool IsSymbol(const std::string& s) {
  if (s.empty()) return false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    if (!(std::isalnum(c) || c == '_' || (i == 0 && c == '?'))) return false;
  }
  return true;
}

}  // namespace

std::string ToString(const SymbolicPredicate& p) {
  std::string s = p.name + "(";
  for (std::size_t i = 0; i < p.args.size(); ++i) s += (i ? ", " : "") + p.args[i];
  return s + ")";
}

std::string ToString(const Goal& g) {
  std::string s;
  for (std::size_t i = 0; i < g.conjunction.size(); ++i) s += (i ? " & " : "") + ToString(g.conjunction[i]);
  return s;
}

std::optional<Goal> ParseGoal(const std::string& text) {
  Goal g;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t amp = text.find('&', pos);
    const std::string part = Trim(text.substr(pos, amp == std::string::npos ? std::string::npos : amp - pos));
    const std::size_t open = part.find('(');
    if (open == std::string::npos || part.back() != ')') return std::nullopt;
    SymbolicPredicate p;
    p.name = Trim(part.substr(0, open));
    if (!IsSymbol(p.name)) return std::nullopt;
    const std::string inner = part.substr(open + 1, part.size() - open - 2);
    std::size_t a = 0;
    while (a <= inner.size()) {
      const std::size_t comma = inner.find(',', a);
      const std::string arg = Trim(inner.substr(a, comma == std::string::npos ? std::string::npos : comma - a));
      if (!IsSymbol(arg)) return std::nullopt;
      p.args.push_back(arg);
      if (comma == std::string::npos) break;
      a = comma + 1;
    }
    g.conjunction.push_back(p);
    if (amp == std::string::npos) break;
    pos = amp + 1;
  }
  if (g.conjunction.empty()) return std::nullopt;
  return g;
}

Goal Bind(const Goal& g, const std::map<std::string, std::string>& bindings) {
  Goal out = g;
  for (auto& p : out.conjunction) {
    for (auto& a : p.args) {
      const auto it = bindings.find(a);
      if (it != bindings.end()) a = it->second;
    }
  }
  return out;
}

Goal Generalise(const Goal& g, const std::map<std::string, std::string>& bindings) {
  Goal out = g;
  for (auto& p : out.conjunction) {
    for (auto& a : p.args) {
      for (const auto& [var, value] : bindings) {
        if (a == value) a = var;
      }
    }
  }
  return out;
}

}  // namespace irl::agent::knowledge
