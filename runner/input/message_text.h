// Text helpers of the error messages of every reader: the nearest valid name ("did you mean"),
// quoted lists, and input bytes made printable (invalid UTF-8 escaped, prefixes cut at a
// character boundary).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace irl::runner {

// Levenshtein edit distance (insertions, deletions, substitutions; bytes).
std::size_t EditDistance(const std::string& a, const std::string& b);

// The candidate nearest to word if it is close enough to be a likely typo (or word is a
// prefix of it), else "". Ties go to the earliest candidate.
std::string NearestCandidate(const std::string& word, const std::vector<std::string>& candidates);

// " did you mean `X`?" for the nearest candidate, or "" if none is close.
std::string DidYouMean(const std::string& word, const std::vector<std::string>& candidates);

// "a, b, c" (each in backquotes), or "(none)" if empty.
std::string JoinQuoted(const std::vector<std::string>& items);

// text with every byte that is not part of a well-formed UTF-8 sequence replaced by `\xNN`,
// so that messages quoting input bytes can be printed and embedded in JSON reports.
std::string EscapeInvalidUtf8(const std::string& text);

// At most max_bytes of the start of text (valid UTF-8), cut at a character boundary.
std::string Utf8Prefix(const std::string& text, std::size_t max_bytes);

}  // namespace irl::runner
