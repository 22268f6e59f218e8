#include "agent/learning/example_codec.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace irl::agent::learning {
namespace {

constexpr char kMagic[] = "IRLX";
constexpr std::uint32_t kVersion = 1;
constexpr std::uint32_t kMaxSize = 1024;

void Put32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

std::uint32_t Get32(const std::string& s, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(static_cast<unsigned char>(s[at + i])) << (8 * i);
  return v;
}

}  // namespace

std::string EncodeExample(const TrainingExample& e) {
  const std::size_t n = static_cast<std::size_t>(e.shape.size);
  if (e.shape.size <= 0 || e.shape.pixels.size() != n * n)
    throw std::invalid_argument("EncodeExample: inconsistent shape image");
  if (!e.labels.labels.empty() && (e.labels.size != e.shape.size || e.labels.labels.size() != n * n))
    throw std::invalid_argument("EncodeExample: label map of another size");
  std::string out(kMagic, 4);
  Put32(out, kVersion);
  Put32(out, static_cast<std::uint32_t>(n));
  for (std::uint8_t p : e.shape.pixels) out.push_back(static_cast<char>(p ? 1 : 0));
  for (std::size_t i = 0; i < n * n; ++i)
    out.push_back(static_cast<char>(e.labels.labels.empty() ? 0 : e.labels.labels[i]));
  char mpp[8];
  std::memcpy(mpp, &e.shape.metres_per_px, 8);
  out.append(mpp, 8);
  return out;
}

TrainingExample DecodeExample(const std::string& bytes) {
  if (bytes.size() < 12 || bytes.compare(0, 4, kMagic) != 0)
    throw std::runtime_error("training example: bad magic or truncated header");
  if (Get32(bytes, 4) != kVersion)
    throw std::runtime_error("training example: unsupported version " + std::to_string(Get32(bytes, 4)));
  const std::uint32_t n = Get32(bytes, 8);
  if (n == 0 || n > kMaxSize) throw std::runtime_error("training example: bad size " + std::to_string(n));
  const std::size_t px = static_cast<std::size_t>(n) * n;
  if (bytes.size() != 12 + 2 * px + 8)
    throw std::runtime_error("training example: " + std::to_string(bytes.size()) + " bytes, expected " +
                             std::to_string(12 + 2 * px + 8));
  TrainingExample e;
  e.shape.size = e.labels.size = static_cast<int>(n);
  e.shape.pixels.resize(px);
  e.labels.labels.resize(px);
  for (std::size_t i = 0; i < px; ++i) {
    const auto p = static_cast<unsigned char>(bytes[12 + i]);
    const auto l = static_cast<std::int8_t>(bytes[12 + px + i]);
    if (p > 1) throw std::runtime_error("training example: shape pixel " + std::to_string(i) + " is not 0 or 1");
    if (l < -1 || l > 1) throw std::runtime_error("training example: label " + std::to_string(i) + " is not -1, 0 or 1");
    e.shape.pixels[i] = p;
    e.labels.labels[i] = l;
  }
  std::memcpy(&e.shape.metres_per_px, bytes.data() + 12 + 2 * px, 8);
  if (!std::isfinite(e.shape.metres_per_px) || e.shape.metres_per_px <= 0)
    throw std::runtime_error("training example: bad metres_per_px");
  return e;
}

}  // namespace irl::agent::learning
