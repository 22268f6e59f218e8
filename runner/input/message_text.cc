#include "runner/input/message_text.h"

#include <algorithm>
#include <cstdio>

namespace irl::runner {

std::size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string NearestCandidate(const std::string& word,
                             const std::vector<std::string>& candidates) {
  // Rank: a candidate that word begins (a truncated key such as "yaw" for "yaw_deg") first,
  // then by edit distance; a candidate qualifies if it is close or prefix-related.
  std::string best;
  std::pair<int, std::size_t> best_rank{2, 0};
  for (const std::string& c : candidates) {
    const std::size_t d = EditDistance(word, c);
    const std::size_t max_len = std::max(word.size(), c.size());
    const std::size_t limit = std::max<std::size_t>(2, max_len / 4);
    const bool close = d <= limit && d < max_len;
    const bool word_begins_c = word.size() >= 2 && c.rfind(word, 0) == 0;
    const bool c_begins_word = c.size() >= 2 && word.rfind(c, 0) == 0;
    if (!close && !word_begins_c && !c_begins_word) continue;
    const std::pair<int, std::size_t> rank{word_begins_c ? 0 : 1, d};
    if (rank < best_rank) {
      best = c;
      best_rank = rank;
    }
  }
  return best;
}

std::string DidYouMean(const std::string& word, const std::vector<std::string>& candidates) {
  const std::string nearest = NearestCandidate(word, candidates);
  return nearest.empty() ? std::string() : " did you mean `" + nearest + "`?";
}

std::string JoinQuoted(const std::vector<std::string>& items) {
  if (items.empty()) return "(none)";
  std::string s;
  for (std::size_t i = 0; i < items.size(); ++i) {
    s += (i ? ", `" : "`") + items[i] + "`";
  }
  return s;
}

namespace {

// The length (1..4) of the well-formed UTF-8 sequence starting at text[i], or 0 if none
// (RFC 3629: no overlong forms, no surrogates, nothing above U+10FFFF).
std::size_t Utf8SequenceLength(const std::string& text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b0 = byte(i);
  if (b0 < 0x80) return 1;
  std::size_t n = 0;
  unsigned char lo = 0x80, hi = 0xBF;  // allowed range of the second byte
  if (b0 >= 0xC2 && b0 <= 0xDF) {
    n = 2;
  } else if (b0 >= 0xE0 && b0 <= 0xEF) {
    n = 3;
    if (b0 == 0xE0) lo = 0xA0;
    if (b0 == 0xED) hi = 0x9F;
  } else if (b0 >= 0xF0 && b0 <= 0xF4) {
    n = 4;
    if (b0 == 0xF0) lo = 0x90;
    if (b0 == 0xF4) hi = 0x8F;
  } else {
    return 0;
  }
  if (i + n > text.size()) return 0;
  if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k) {
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  }
  return n;
}

}  // namespace

std::string EscapeInvalidUtf8(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = Utf8SequenceLength(text, i);
    if (n == 0) {
      static const char kHex[] = "0123456789ABCDEF";
      const auto b = static_cast<unsigned char>(text[i]);
      out += "\\x";
      out += kHex[b >> 4];
      out += kHex[b & 0xF];
      ++i;
    } else {
      out.append(text, i, n);
      i += n;
    }
  }
  return out;
}

std::string Utf8Prefix(const std::string& text, std::size_t max_bytes) {
  std::size_t end = 0;
  while (end < text.size()) {
    const std::size_t n = std::max<std::size_t>(1, Utf8SequenceLength(text, end));
    if (end + n > max_bytes) break;
    end += n;
  }
  return text.substr(0, end);
}

}  // namespace irl::runner
