#include "runner/replay.h"

#include <cstdio>
#include <filesystem>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "runner/input_error.h"
#include "runner/output_dir.h"
#include "sim/hash.h"
#include "sim/recording.h"
#include "sim/renderer.h"
#include "sim/sim_error.h"
#include "sim/world.h"

namespace irl::runner {
namespace {

std::string TickName(const char* what, std::int64_t tick) {
  char b[64];
  std::snprintf(b, sizeof(b), "%s_%06lld.png", what, static_cast<long long>(tick));
  return b;
}

std::string EncodePng(const cv::Mat& m, const std::string& name) {
  std::vector<unsigned char> buf;
  if (!cv::imencode(".png", m, buf)) throw std::runtime_error(name + ": PNG encoding failed");
  return std::string(buf.begin(), buf.end());
}

void WriteFrames(const io::RgbdFrame& f, std::int64_t tick, const std::string& dir,
                 ReplayReport* report, bool with_depth) {
  const int w = f.intrinsics.width, h = f.intrinsics.height;
  cv::Mat rgb(h, w, CV_8UC3, const_cast<std::uint8_t*>(f.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  const std::string rgb_name = TickName((f.camera + "_rgb").c_str(), tick);
  WriteFileAtomic(dir + "/" + rgb_name, EncodePng(bgr, rgb_name));
  report->files_written.push_back(rgb_name);
  if (!with_depth) return;
  // 16-bit depth in millimetres (0 = no return), the usual RGB-D convention.
  cv::Mat depth_mm(h, w, CV_16UC1);
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      const double mm = f.depth[static_cast<std::size_t>(r) * w + c] * 1000.0 + 0.5;
      depth_mm.at<std::uint16_t>(r, c) = static_cast<std::uint16_t>(mm > 65535 ? 65535 : mm);
    }
  }
  const std::string depth_name = TickName((f.camera + "_depth_mm").c_str(), tick);
  WriteFileAtomic(dir + "/" + depth_name, EncodePng(depth_mm, depth_name));
  report->files_written.push_back(depth_name);
}

}  // namespace

ReplayReport Replay(const ReplayOptions& options) {
  sim::Recording rec;
  try {
    rec = sim::ReadRecording(options.recording_path);
  } catch (const sim::SimError& e) {
    throw InputError(options.recording_path, "", e.what());
  }
  ReplayReport report;
  report.ticks_in_recording = static_cast<std::int64_t>(rec.ticks.size());
  if (rec.ticks.empty()) throw InputError(options.recording_path, "", "the recording holds no tick");
  const std::int64_t last = report.ticks_in_recording - 1;
  const std::int64_t from = options.from.value_or(0);
  const std::int64_t to = options.to.value_or(options.from && !options.to ? from : last);
  if (from < 0 || from > last) {
    throw InputError(options.recording_path, "--frame/--from",
                     "tick " + std::to_string(from) + " is outside the recording's 0.." + std::to_string(last));
  }
  if (to < from || to > last) {
    throw InputError(options.recording_path, "--to",
                     "tick " + std::to_string(to) + " must be in " + std::to_string(from) + ".." + std::to_string(last));
  }
  sim::WorldSpec spec;  // the recorded MJCF is self-contained
  std::unique_ptr<const sim::World> world;
  try {
    world = sim::World::FromXml(rec.world_xml, spec);
  } catch (const sim::SimError& e) {
    throw InputError(options.recording_path, "world_xml", e.what());
  }
  if (world->model()->nq != rec.nq || world->model()->nmocap != rec.nmocap) {
    throw InputError(options.recording_path, "", "recorded sizes do not match its model");
  }
  if (!options.out_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(options.out_dir, ec);
    if (ec) throw InputError(options.out_dir, "--out", "cannot create the folder: " + ec.message());
  }
  sim::SimState state(*world);
  sim::Renderer renderer(*world);
  for (std::int64_t t = from; t <= to; ++t) {
    const sim::TickRecord& r = rec.ticks[t];
    sim::RestoreTick(*world, state, r);
    const io::RgbdFrame wrist = renderer.Render(state, world->wrist_camera(), "wrist");
    const std::uint64_t h = sim::Fnv1a64(wrist.rgb.data(), wrist.rgb.size());
    if (r.wrist_hash != 0 && h != r.wrist_hash) report.mismatched_ticks.push_back(t);
    ++report.ticks_checked;
    report.timeline.push_back(r.timeline);
    if (!options.out_dir.empty()) {
      WriteFrames(wrist, t, options.out_dir, &report, true);
      const io::RgbdFrame scene = renderer.Render(state, world->scene_camera(), "scene");
      WriteFrames(scene, t, options.out_dir, &report, false);
    }
  }
  return report;
}

}  // namespace irl::runner
