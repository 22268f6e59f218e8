// Key paths into JSON documents, in the one syntax of every reader and message: keys joined by
// '.', array indices in brackets, e.g. "world.objects[1].pose.yaw_deg"; the document itself is
// the empty path "". Keys are written as they are (a key holding '.' or '[' reads ambiguously in
// a message, which names the value for a person, not for a parser). Shared by agent/ and runner/,
// hence here: sim/io/ is the one simulator folder agent/ may include.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>

namespace irl::io {

// path + "." + key ("key" at the root).
inline std::string JsonPathKey(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

// path + "[index]".
inline std::string JsonPathIndex(const std::string& path, std::size_t index) {
  return path + "[" + std::to_string(index) + "]";
}

// `inner` (a path relative to a value) as a path of the document that holds the value at `outer`.
inline std::string JsonPathJoin(const std::string& outer, const std::string& inner) {
  if (outer.empty()) return inner;
  if (inner.empty()) return outer;
  return inner.front() == '[' ? outer + inner : outer + "." + inner;
}

// Bad input found at a key path of a JSON document (DESIGN.md §7, the third tier). The file (""
// if the reader was given the parsed document), the path and the message are fields, so that
// the caller that knows the file places the error without parsing text.
// what() = "<file>: <path>: <message>", the empty parts left out.
class JsonInputError : public std::invalid_argument {
 public:
  JsonInputError(std::string file, std::string path, std::string message)
      : std::invalid_argument(Format(file, path, message)),
        file_(std::move(file)),
        path_(std::move(path)),
        message_(std::move(message)) {}
  JsonInputError(std::string path, std::string message)
      : JsonInputError(std::string(), std::move(path), std::move(message)) {}

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  const std::string& message() const { return message_; }

 private:
  static std::string Format(const std::string& file, const std::string& path, const std::string& message) {
    std::string s;
    if (!file.empty()) s += file + ": ";
    if (!path.empty()) s += path + ": ";
    return s + message;
  }
  std::string file_;
  std::string path_;
  std::string message_;
};

}  // namespace irl::io
