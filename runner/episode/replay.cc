#include "runner/episode/replay.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <set>

#include <nlohmann/json.hpp>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "reports/html/replay_page.h"
#include "runner/input/input_error.h"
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

// Depth as a colour map (near = red, far = blue, no return = black), BGR for imencode.
cv::Mat DepthColour(const io::RgbdFrame& f) {
  const int w = f.intrinsics.width, h = f.intrinsics.height;
  cv::Mat v(h, w, CV_8UC1);
  cv::Mat none(h, w, CV_8UC1);
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      const double d = f.depth[static_cast<std::size_t>(r) * w + c];
      const double u = (kReplayDepthFarM - d) / (kReplayDepthFarM - kReplayDepthNearM);
      v.at<std::uint8_t>(r, c) = static_cast<std::uint8_t>(std::lround(255.0 * (u < 0 ? 0 : u > 1 ? 1 : u)));
      none.at<std::uint8_t>(r, c) = d > 0 ? 0 : 255;
    }
  }
  cv::Mat colour;
  cv::applyColorMap(v, colour, cv::COLORMAP_TURBO);
  colour.setTo(cv::Scalar(0, 0, 0), none);
  return colour;
}

// The colour bar of DepthColour: 256 x 12 px, near (left) to far (right).
cv::Mat DepthColourBar() {
  cv::Mat v(12, 256, CV_8UC1);
  for (int r = 0; r < v.rows; ++r) {
    for (int c = 0; c < v.cols; ++c) v.at<std::uint8_t>(r, c) = static_cast<std::uint8_t>(255 - c);
  }
  cv::Mat colour;
  cv::applyColorMap(v, colour, cv::COLORMAP_TURBO);
  return colour;
}

cv::Mat Bgr(const io::RgbdFrame& f) {
  cv::Mat rgb(f.intrinsics.height, f.intrinsics.width, CV_8UC3, const_cast<std::uint8_t*>(f.rgb.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

// An image of the replay page: shrunk by `shrink` in each dimension (pixel-area averaging),
// lossy WebP at `quality`, as a data: URI. The page only shows it; hashes are taken before.
std::string PageImage(const cv::Mat& bgr, int shrink, int quality) {
  cv::Mat small = bgr;
  if (shrink > 1) cv::resize(bgr, small, cv::Size(bgr.cols / shrink, bgr.rows / shrink), 0, 0, cv::INTER_AREA);
  std::vector<unsigned char> buf;
  if (!cv::imencode(".webp", small, buf, {cv::IMWRITE_WEBP_QUALITY, quality})) {
    throw std::runtime_error("replay page: WebP encoding failed");
  }
  return reports::html::DataUri("image/webp", std::string(buf.begin(), buf.end()));
}

}  // namespace

ReplayReport Replay(const ReplayOptions& options) {
  sim::Recording rec;
  try {
    rec = sim::ReadRecording(options.recording_path);
  } catch (const sim::SimError& e) {
    // The message already begins with the path; InputError adds it again.
    std::string message = e.what();
    const std::string prefix = options.recording_path + ": ";
    if (message.rfind(prefix, 0) == 0) message.erase(0, prefix.size());
    throw InputError(options.recording_path, "", message);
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
  sim::WorldSpec spec;  // the recorded MJCF is self-contained but for the tag textures' folder
  if (!options.assets_dir.empty()) spec.robot_mjcf_path = options.assets_dir + "/robot/ur10e_2f85.xml";
  std::unique_ptr<const sim::World> world;
  try {
    world = sim::World::FromXml(rec.world_xml, spec);
  } catch (const sim::SimError& e) {
    throw InputError(options.recording_path, "world_xml", e.what());
  }
  if (world->model()->nq != rec.nq || world->model()->nmocap != rec.nmocap) {
    throw InputError(options.recording_path, "", "recorded sizes do not match its model");
  }
  // The replay page is one file; its images are embedded (nothing is written beside it).
  const bool html = !options.html_page.empty();
  if (html) {
    if (options.html_every < 1) throw InputError(options.html_page, "--html-every", "must be >= 1");
    if (options.html_quality < 1 || options.html_quality > 100) {
      throw InputError(options.html_page, "--html-quality", "must be in 1..100");
    }
    const int max_shrink = std::min(world->image_width(), world->image_height());
    if (options.html_shrink < 1 || options.html_shrink > max_shrink) {
      throw InputError(options.html_page, "--html-shrink", "must be in 1.." + std::to_string(max_shrink));
    }
    const std::filesystem::path page(options.html_page);
    std::error_code ec;
    if (std::filesystem::is_directory(page, ec)) throw InputError(options.html_page, "--html", "is a folder, not a page");
    ec.clear();
    if (!page.parent_path().empty()) std::filesystem::create_directories(page.parent_path(), ec);
    if (ec) throw InputError(options.html_page, "--html", "cannot create its folder: " + ec.message());
  }
  if (!options.out_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(options.out_dir, ec);
    if (ec) throw InputError(options.out_dir, "--out", "cannot create the folder: " + ec.message());
  }
  report.first_tick = from;
  if (!options.verify && options.out_dir.empty() && options.html_page.empty()) {
    // Listing only (--events): nothing is re-rendered, so nothing is checked.
    for (std::int64_t t = from; t <= to; ++t) {
      report.timeline.push_back(rec.ticks[t].timeline);
      report.times_s.push_back(rec.ticks[t].time_s);
    }
    return report;
  }
  reports::html::ReplayPageData page;
  std::set<std::int64_t> extra(options.html_extra_ticks.begin(), options.html_extra_ticks.end());
  for (const ReplayOptions::TickPicture& p : options.html_pictures) extra.insert(p.tick);
  for (std::int64_t t = 0; html && t < from; ++t) {  // the phase the range starts in
    const nlohmann::json j = nlohmann::json::parse(rec.ticks[t].timeline, nullptr, false);
    if (j.is_object() && j.contains("phase") && j["phase"].is_string()) page.initial_phase = j["phase"].get<std::string>();
  }
  sim::SimState state(*world);
  sim::Renderer renderer(*world);
  for (std::int64_t t = from; t <= to; ++t) {
    const sim::TickRecord& r = rec.ticks[t];
    sim::RestoreTick(*world, state, r);
    const io::RgbdFrame wrist = renderer.Render(state, world->wrist_camera(), "wrist");
    const std::uint64_t h = sim::Fnv1a64(wrist.rgb.data(), wrist.rgb.size());
    const bool mismatch = r.wrist_hash != 0 && h != r.wrist_hash;
    if (mismatch) report.mismatched_ticks.push_back(t);
    ++report.ticks_checked;
    report.recorded_hashes.push_back(r.wrist_hash);
    report.rerendered_hashes.push_back(h);
    report.timeline.push_back(r.timeline);
    report.times_s.push_back(r.time_s);
    const bool page_frame = html && ((t - from) % options.html_every == 0 || r.timeline != "{}" || mismatch || t == to ||
                                   extra.count(t) > 0);
    std::optional<io::RgbdFrame> scene;
    if (!options.out_dir.empty() || page_frame) scene = renderer.Render(state, world->scene_camera(), "scene");
    if (!options.out_dir.empty()) {
      WriteFrames(wrist, t, options.out_dir, &report, true);
      WriteFrames(*scene, t, options.out_dir, &report, false);
    }
    if (html) page.ticks.push_back({t, r.time_s, r.timeline});
    if (page_frame) {
      reports::html::ReplayFrame f;
      f.tick = t;
      f.wrist_rgb = PageImage(Bgr(wrist), options.html_shrink, options.html_quality);
      f.wrist_depth = PageImage(DepthColour(wrist), options.html_shrink, options.html_quality);
      f.scene_rgb = PageImage(Bgr(*scene), options.html_shrink, options.html_quality);
      f.recorded_hash = r.wrist_hash;
      f.rerendered_hash = h;
      for (const ReplayOptions::TickPicture& p : options.html_pictures) {
        if (p.tick == t) page.decision_pictures[t].push_back({p.caption, p.src});
      }
      page.frames.push_back(std::move(f));
    }
  }
  if (html) {
    page.depth_colorbar = reports::html::DataUri("image/png", EncodePng(DepthColourBar(), "depth colour bar"));
    page.image_width = world->image_width() / options.html_shrink;
    page.image_height = world->image_height() / options.html_shrink;
    const std::string rec_name = options.recording_label.empty() ? options.recording_path : options.recording_label;
    page.image_note = "Images: WebP (quality " + std::to_string(options.html_quality) + ") at " +
                      std::to_string(page.image_width) + " x " + std::to_string(page.image_height) + " px of the " +
                      std::to_string(world->image_width()) + " x " + std::to_string(world->image_height()) +
                      " px render, embedded in this page. The hashes are of the raw re-rendered frame, before "
                      "compression. Lossless PNGs of any tick: irlbench replay " + rec_name + " --frame N --out DIR.";
    page.depth_near_m = kReplayDepthNearM;
    page.depth_far_m = kReplayDepthFarM;
    page.title = options.html_title;
    if (page.title.empty()) {
      const nlohmann::json meta = nlohmann::json::parse(rec.meta, nullptr, false);
      page.title = meta.is_object() && meta.contains("scenario") && meta["scenario"].is_string()
                       ? meta["scenario"].get<std::string>()
                       : std::filesystem::path(options.recording_path).filename().string();
    }
    page.recording_path = rec_name;
    page.report_href = options.report_href;
    page.ticks_in_recording = report.ticks_in_recording;
    page.ticks_checked = report.ticks_checked;
    page.mismatched_ticks = report.mismatched_ticks;
    report.html_frames = static_cast<int>(page.frames.size());
    const std::string html_text = reports::html::ReplayPageHtml(page);
    WriteFileAtomic(options.html_page, html_text);
    report.html_bytes = html_text.size();
    report.files_written.push_back(options.html_page);
  }
  return report;
}

}  // namespace irl::runner
