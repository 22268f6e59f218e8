#include "agent/language/hearing_merge.h"

#include <cmath>
#include <map>

namespace irl::agent::language {

bool MergedHearing::AllSure() const {
  for (SlotGrade g : grades) {
    if (g != SlotGrade::kSure) return false;
  }
  return !grades.empty();
}

int MergedHearing::FirstLost() const {
  for (std::size_t i = 0; i < grades.size(); ++i) {
    if (grades[i] == SlotGrade::kLost) return static_cast<int>(i);
  }
  return -1;
}

std::string MergedHearing::AnchorBefore(int slot) const {
  for (int i = slot - 1; i >= 0; --i) {
    if (grades[static_cast<std::size_t>(i)] == SlotGrade::kSure) return words[static_cast<std::size_t>(i)];
  }
  return "";
}

std::string MergedHearing::Text() const {
  std::string t;
  for (const std::string& w : words) {
    if (w.empty()) continue;
    t += (t.empty() ? "" : " ") + w;
  }
  return t;
}

std::string HeardText(const MergedHearing& m, bool with_doubtful) {
  std::string t;
  for (std::size_t i = 0; i < m.words.size(); ++i) {
    const bool take = m.grades[i] == SlotGrade::kSure || (with_doubtful && m.grades[i] == SlotGrade::kDoubtful);
    if (take && !m.words[i].empty()) t += (t.empty() ? "" : " ") + m.words[i];
  }
  return t;
}

MergedHearing MergeHearings(const Lexicon& lexicon, const std::vector<Hearing>& hearings, double min_confidence,
                            double floor_confidence) {
  MergedHearing m;
  if (hearings.empty()) return m;
  const std::size_t n = hearings.back().words.size();
  m.words.assign(n, "");
  m.grades.assign(n, SlotGrade::kLost);
  for (std::size_t i = 0; i < n; ++i) {
    std::map<std::string, int> votes;  // in-vocabulary word -> hearings that heard it here
    std::string confident, doubtful;
    for (const Hearing& h : hearings) {
      if (h.words.size() != n) continue;
      const std::string& w = h.words[i];
      ++votes[w];
      if (!lexicon.KnowsWord(w)) continue;  // a word outside the vocabulary is sure only heard twice
      if (h.confidence >= min_confidence) confident = w;  // the latest confident hearing wins
      else if (h.confidence >= floor_confidence || (std::isnan(h.confidence) && floor_confidence <= 0.0)) doubtful = w;
    }
    std::string agreed;
    for (const auto& [w, v] : votes) {
      if (v >= 2) agreed = w;
    }
    if (!confident.empty()) {
      m.words[i] = confident;
      m.grades[i] = SlotGrade::kSure;
    } else if (!agreed.empty()) {
      m.words[i] = agreed;
      m.grades[i] = SlotGrade::kSure;
    } else if (!doubtful.empty()) {
      m.words[i] = doubtful;
      m.grades[i] = SlotGrade::kDoubtful;
    }
  }
  return m;
}

}  // namespace irl::agent::language
