#include "reports/html/replay_page.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <utility>

#include <nlohmann/json.hpp>

#include "reports/html/decision_figures.h"
#include "reports/html/page.h"
#include "reports/html/table.h"
#include "reports/svg_plot.h"
#include "reports/timeline_description.h"

namespace irl::reports::html {
namespace {

using nlohmann::json;

std::string Tick6(std::int64_t t) {
  char b[32];
  std::snprintf(b, sizeof(b), "%06lld", static_cast<long long>(t));
  return b;
}

std::string Seconds(double t) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.2f", t);
  return b;
}

constexpr const char* kCss = R"css(
* { box-sizing: border-box; }
body { font-family: "DejaVu Sans", "Liberation Sans", Arial, sans-serif; margin: 0 auto; max-width: 1400px;
       padding: 12px 20px 40px; color: #1f2328; font-size: 14px; }
h1 { font-size: 22px; margin: 6px 0; } h2 { font-size: 17px; margin: 20px 0 6px; border-bottom: 1px solid #d0d7de; }
.muted { color: #57606a; }
#phase-legend { display: flex; flex-wrap: wrap; gap: 4px 14px; font-size: 12px; margin: 2px 0 8px; }
#phase-legend i { display: inline-block; width: 11px; height: 11px; margin-right: 4px; vertical-align: -1px; opacity: 0.9; }
#hash-check { padding: 6px 12px; border-radius: 6px; font-weight: 600; margin: 8px 0; }
#hash-check.ok { background: #e6f4ea; color: #1a7f37; border: 1px solid #1a7f37; }
#hash-check.mismatch { background: #fff1f0; color: #c62828; border: 2px solid #c62828; }
table { border-collapse: collapse; font-size: 13px; } th, td { border: 1px solid #d0d7de; padding: 2px 8px; text-align: left; vertical-align: top; }
th { background: #f6f8fa; } td.num { text-align: right; font-family: monospace; }
#events-box { max-height: 260px; overflow: auto; border: 1px solid #d0d7de; display: inline-block; }
#player { display: none; position: sticky; top: 0; background: #ffffff; padding: 8px 0; z-index: 2;
          border-bottom: 1px solid #d0d7de; align-items: center; gap: 8px; flex-wrap: wrap; }
.js #player { display: flex; }
#slider { flex: 1 1 400px; }
.frame { display: flex; gap: 14px; border-top: 1px solid #d0d7de; padding: 10px 0; flex-wrap: wrap; }
.js .frame { display: none; } .js .frame.current { display: flex; }
.frame.event h3 { color: #0b5cad; } .frame.mismatch h3 { color: #c62828; }
.frame h3 { font-size: 15px; margin: 0 0 6px; flex-basis: 100%; }
.images { display: grid; grid-template-columns: repeat(2, minmax(0, 460px)); gap: 8px; flex: 2 1 600px; }
figure { margin: 0; } figure img { width: 100%; height: auto; border: 1px solid #d0d7de; image-rendering: auto; background: #eeeeee; }
figcaption { font-size: 12px; color: #57606a; }
aside.timeline { flex: 1 1 320px; min-width: 300px; }
aside.timeline ul { margin: 4px 0; padding-left: 18px; } aside.timeline pre { background: #f6f8fa; padding: 6px; font-size: 11px;
  white-space: pre-wrap; word-break: break-word; max-height: 320px; overflow: auto; }
.badge { display: inline-block; padding: 0 8px; border-radius: 10px; font-size: 12px; color: #ffffff; margin-left: 6px; }
.badge.ok { background: #1a7f37; } .badge.bad { background: #c62828; } .badge.none { background: #8c959f; }
table.hashes { margin: 4px 0 8px; font-size: 12px; } table.hashes code { font-size: 12px; }
table.hashes.mismatch td.match { color: #c62828; font-weight: 600; } table.hashes.ok td.match { color: #1a7f37; }
button { font-size: 13px; }
)css";

// Toggles the frame list into a slider. The page is complete without it.
constexpr const char* kScript = R"js(
(function () {
  var d = document;
  d.documentElement.className += ' js';
  var frames = [].slice.call(d.querySelectorAll('section.frame'));
  if (!frames.length) return;
  var slider = d.getElementById('slider'), label = d.getElementById('slider-label');
  var cur = 0, timer = null;
  slider.max = frames.length - 1;
  function show(i) {
    i = Math.max(0, Math.min(frames.length - 1, i));
    frames[cur].classList.remove('current');
    cur = i;
    frames[cur].classList.add('current');
    slider.value = i;
    label.textContent = 'frame ' + (i + 1) + ' / ' + frames.length + ', tick ' + frames[i].getAttribute('data-tick') +
        ', t = ' + frames[i].getAttribute('data-time') + ' s';
  }
  function findEvent(step) {
    for (var i = cur + step; i >= 0 && i < frames.length; i += step) {
      if (frames[i].classList.contains('event')) return show(i);
    }
  }
  function fromHash() {
    var id = location.hash.slice(1);
    for (var i = 0; i < frames.length; ++i) if (frames[i].id === id) return show(i);
  }
  slider.addEventListener('input', function () { show(+slider.value); });
  d.getElementById('prev').onclick = function () { show(cur - 1); };
  d.getElementById('next').onclick = function () { show(cur + 1); };
  d.getElementById('prev-event').onclick = function () { findEvent(-1); };
  d.getElementById('next-event').onclick = function () { findEvent(1); };
  d.getElementById('play').onclick = function () {
    if (timer) { clearInterval(timer); timer = null; this.textContent = 'play'; return; }
    this.textContent = 'pause';
    timer = setInterval(function () { if (cur + 1 >= frames.length) show(0); else show(cur + 1); }, 150);
  };
  d.addEventListener('keydown', function (e) {
    if (e.target === slider) return;
    if (e.key === 'ArrowRight') show(cur + 1);
    if (e.key === 'ArrowLeft') show(cur - 1);
  });
  window.addEventListener('hashchange', fromHash);
  show(0);
  fromHash();
})();
)js";

// Distinct deterministic colours for any number of phases (golden-angle hues).
std::string PhaseColour(int i) {
  const double h = std::fmod(i * 137.508, 360.0) / 60.0, s = 0.55, l = 0.62;
  const double c = (1 - std::fabs(2 * l - 1)) * s, x = c * (1 - std::fabs(std::fmod(h, 2.0) - 1)), m = l - c / 2;
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(h)) {
    case 0: r = c, g = x; break;
    case 1: r = x, g = c; break;
    case 2: g = c, b = x; break;
    case 3: g = x, b = c; break;
    case 4: r = x, b = c; break;
    default: r = c, b = x; break;
  }
  char out[8];
  std::snprintf(out, sizeof(out), "#%02x%02x%02x", static_cast<int>(std::lround((r + m) * 255)),
                static_cast<int>(std::lround((g + m) * 255)), static_cast<int>(std::lround((b + m) * 255)));
  return out;
}

// A strip of the agent's phases over time, with event markers, and its legend (HTML).
std::string PhaseStrip(const ReplayPageData& data) {
  if (data.ticks.empty()) return "";
  const double t0 = data.ticks.front().time_s, t1 = std::max(data.ticks.back().time_s, t0 + 1e-6);
  const int width = 1100, left = 10, right = width - 10, top = 22, bar_h = 26;
  auto X = [&](double t) { return left + (t - t0) / (t1 - t0) * (right - left); };
  struct Segment {
    std::string phase;
    double from, to;
  };
  std::vector<Segment> segments;
  std::vector<std::pair<double, std::string>> markers;  // time, description
  std::map<std::string, int> colour_of;
  if (!data.initial_phase.empty()) {
    segments.push_back({data.initial_phase, t0, t1});
    colour_of[data.initial_phase] = 0;
  }
  for (const ReplayTickInfo& t : data.ticks) {
    if (t.timeline == "{}") continue;
    const json j = ParseTimelineEntry(t.timeline);
    if (j.is_object() && j.contains("phase") && j["phase"].is_string()) {
      if (!segments.empty()) segments.back().to = t.time_s;
      const std::string p = j["phase"].get<std::string>();
      segments.push_back({p, t.time_s, t1});
      if (!colour_of.count(p)) {
        const int n = static_cast<int>(colour_of.size());
        colour_of[p] = n;
      }
    }
    bool other = false;
    if (j.is_object()) {
      for (auto it = j.begin(); it != j.end(); ++it) other = other || it.key() != "phase";
    }
    if (other) markers.emplace_back(t.time_s, DescribeTimelineEntryLine(t.timeline));
  }
  const int height = top + bar_h + 34;
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" id=\"phase-strip\" class=\"plot\" width=\"" +
                  std::to_string(width) + "\" height=\"" + std::to_string(height) + "\" viewBox=\"0 0 " +
                  std::to_string(width) + " " + std::to_string(height) +
                  "\" role=\"img\" font-family=\"sans-serif\" font-size=\"10\"><title>Agent phases over simulated time</title>"
                  "<rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>";
  for (const Segment& g : segments) {
    const double x0 = X(g.from), x1 = X(g.to);
    char geo[160];
    std::snprintf(geo, sizeof(geo), "x=\"%.1f\" y=\"%d\" width=\"%.1f\" height=\"%d\"", x0, top, std::max(x1 - x0, 0.5), bar_h);
    s += std::string("<rect ") + geo + " fill=\"" + PhaseColour(colour_of[g.phase]) +
         "\" fill-opacity=\"0.9\" stroke=\"#ffffff\"><title>" + Escape(g.phase + ": " + Seconds(g.from) + " - " + Seconds(g.to) + " s") +
         "</title></rect>";
    if (x1 - x0 > g.phase.size() * 5.6 + 6) {
      char pos[64];
      std::snprintf(pos, sizeof(pos), "x=\"%.1f\" y=\"%d\"", (x0 + x1) / 2, top + bar_h / 2 + 4);
      s += std::string("<text ") + pos + " text-anchor=\"middle\">" + Escape(g.phase) + "</text>";
    }
  }
  for (const auto& [t, what] : markers) {
    char geo[160];
    std::snprintf(geo, sizeof(geo), "x1=\"%.1f\" y1=\"%d\" x2=\"%.1f\" y2=\"%d\"", X(t), top - 8, X(t), top + bar_h + 4);
    s += std::string("<line ") + geo + " stroke=\"#c62828\" stroke-width=\"2\"><title>" + Escape(Seconds(t) + " s: " + what) +
         "</title></line>";
  }
  // Time axis.
  for (double v : svg::NiceTicks(t0, t1, 10)) {
    if (v < t0 - 1e-9 || v > t1 + 1e-9) continue;
    char geo[200];
    std::snprintf(geo, sizeof(geo), "<line x1=\"%.1f\" y1=\"%d\" x2=\"%.1f\" y2=\"%d\" stroke=\"#333333\"/><text x=\"%.1f\" y=\"%d\" text-anchor=\"middle\">",
                  X(v), top + bar_h, X(v), top + bar_h + 5, X(v), top + bar_h + 16);
    s += std::string(geo) + Escape(svg::Num(v)) + " s</text>";
  }
  s += "<text x=\"" + std::to_string(left) + "\" y=\"12\">phases (bars) and events (red marks) over simulated time</text>";
  s += "</svg>\n<div id=\"phase-legend\">";
  std::vector<std::pair<int, std::string>> legend;
  for (const auto& [phase, i] : colour_of) legend.emplace_back(i, phase);
  std::sort(legend.begin(), legend.end());
  for (const auto& [i, phase] : legend) {
    s += "<span><i style=\"background: " + PhaseColour(i) + "\"></i>" + Escape(phase) + "</span>";
  }
  return s + "</div>";
}

// The frame's wrist hashes: recorded while running, re-rendered now, and whether they match.
std::string HashTable(const ReplayFrame& f) {
  const char* cls = !f.hash_recorded() ? "none" : f.hash_matches() ? "ok" : "mismatch";
  const std::string match = !f.hash_recorded() ? "not recorded (the run did not render the wrist camera here)"
                            : f.hash_matches() ? "match"
                                               : "MISMATCH";
  Table table("", {}, std::string("hashes ") + cls);
  table.NoHead().OneLine().Add(Row()
                                   .Th("wrist hash recorded")
                                   .TdHtml("<code>" + (f.hash_recorded() ? HashHex(f.recorded_hash) : std::string("-")) + "</code>")
                                   .Th("re-rendered")
                                   .TdHtml("<code>" + HashHex(f.rerendered_hash) + "</code>")
                                   .Td(match, "match"));
  return table.Html() + "\n";
}

}  // namespace

std::string DataUri(const std::string& mime, const std::string& bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string s = "data:" + mime + ";base64,";
  s.reserve(s.size() + (bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const std::uint32_t v = static_cast<std::uint8_t>(bytes[i]) << 16 | static_cast<std::uint8_t>(bytes[i + 1]) << 8 |
                            static_cast<std::uint8_t>(bytes[i + 2]);
    for (int k = 18; k >= 0; k -= 6) s += kAlphabet[(v >> k) & 63];
  }
  if (i < bytes.size()) {  // 1 or 2 bytes left: pad with '='
    const bool two = i + 1 < bytes.size();
    const std::uint32_t v = static_cast<std::uint8_t>(bytes[i]) << 16 | (two ? static_cast<std::uint8_t>(bytes[i + 1]) << 8 : 0);
    s += kAlphabet[(v >> 18) & 63];
    s += kAlphabet[(v >> 12) & 63];
    s += two ? kAlphabet[(v >> 6) & 63] : '=';
    s += '=';
  }
  return s;
}

std::string HashHex(std::uint64_t hash) {
  char b[24];
  std::snprintf(b, sizeof(b), "%016llx", static_cast<unsigned long long>(hash));
  return b;
}

std::string ReplayPageHtml(const ReplayPageData& data) {
  std::string s = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                  "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" +
                  Escape("irlbench replay: " + data.title) + "</title>\n<style>" + kCss + "</style>\n</head>\n<body>\n";
  s += "<h1>Replay: " + Escape(data.title) + "</h1>\n<p class=\"muted\">Recording <code>" + Escape(data.recording_path) + "</code>, " +
       std::to_string(data.ticks_in_recording) + " control ticks; " + std::to_string(data.frames.size()) +
       " frames on this page (every k-th tick and every tick where something happened), re-rendered from the recorded state.";
  if (!data.report_href.empty()) s += " <a id=\"report-link\" href=\"" + Escape(data.report_href) + "\">Back to the report</a>.";
  s += "</p>\n";
  if (data.mismatched_ticks.empty()) {
    s += "<div id=\"hash-check\" class=\"ok\">All " + std::to_string(data.ticks_checked) +
         " re-rendered wrist frames match the hashes recorded while running.</div>\n";
  } else {
    std::string list;
    for (std::size_t i = 0; i < data.mismatched_ticks.size() && i < 50; ++i) {
      list += (i ? ", " : "") + std::to_string(data.mismatched_ticks[i]);
    }
    if (data.mismatched_ticks.size() > 50) list += ", ...";
    s += "<div id=\"hash-check\" class=\"mismatch\">MISMATCH: the re-rendered wrist frame differs from the recording at " +
         std::to_string(data.mismatched_ticks.size()) + " of " + std::to_string(data.ticks_checked) +
         " ticks (" + list + "). The frames below are what this build renders, not what the agent saw.</div>\n";
  }
  s += PhaseStrip(data) + "\n";

  // Events.
  std::set<std::int64_t> frame_ticks;
  for (const auto& f : data.frames) frame_ticks.insert(f.tick);
  Table events("events", {"tick", "time (s)", "what happened"});
  events.WhenEmpty("Nothing happened in the replayed ticks.");
  for (const ReplayTickInfo& t : data.ticks) {
    if (t.timeline == "{}" || t.timeline.empty()) continue;
    const std::string tick = std::to_string(t.tick);
    events.Add(Row()
                   .TdHtml(frame_ticks.count(t.tick) ? "<a href=\"#f-" + Tick6(t.tick) + "\">" + tick + "</a>" : tick, "num")
                   .TdHtml(Seconds(t.time_s), "num")
                   .Td(DescribeTimelineEntryLine(t.timeline)));
  }
  s += "<h2>Events</h2>\n<div id=\"events-box\">" + events.Html() + "</div>\n";
  if (!data.image_note.empty()) s += "<p class=\"muted\" id=\"image-note\">" + Escape(data.image_note) + "</p>\n";
  if (!data.depth_colorbar.empty()) {
    s += "<p class=\"muted\">Depth colour map: <img src=\"" + Escape(data.depth_colorbar) +
         "\" alt=\"depth colour bar\" width=\"256\" height=\"12\" style=\"vertical-align: middle\"> from " +
         svg::Num(data.depth_near_m) + " m (left) to " + svg::Num(data.depth_far_m) +
         " m (right), clipped; black = no return.</p>\n";
  }

  const bool pictured = std::any_of(data.frames.begin(), data.frames.end(),
                                    [&](const ReplayFrame& f) { return data.decision_pictures.count(f.tick) > 0; });
  if (pictured) s += "<p class=\"muted\" id=\"decision-legend\">Grasp decisions: " + Escape(kDecisionPictureLegend) + "</p>\n";

  // The player and the frames.
  s += "<h2>Frames</h2>\n<div id=\"player\"><button id=\"prev-event\" type=\"button\">&#8676; event</button>"
       "<button id=\"prev\" type=\"button\">&#8592;</button><button id=\"play\" type=\"button\">play</button>"
       "<button id=\"next\" type=\"button\">&#8594;</button><button id=\"next-event\" type=\"button\">event &#8677;</button>"
       "<input id=\"slider\" type=\"range\" min=\"0\" max=\"0\" value=\"0\" aria-label=\"frame\"><span id=\"slider-label\"></span></div>\n";
  // Timeline entries between frames are shown at the next frame, so none is hidden.
  std::size_t ti = 0;
  std::string phase = data.initial_phase.empty() ? "(none yet)" : data.initial_phase;
  const std::set<std::int64_t> mismatched(data.mismatched_ticks.begin(), data.mismatched_ticks.end());
  const std::string image_size =
      "\" width=\"" + std::to_string(data.image_width) + "\" height=\"" + std::to_string(data.image_height) + "\"";
  for (const ReplayFrame& f : data.frames) {
    std::vector<const ReplayTickInfo*> since;
    const ReplayTickInfo* self = nullptr;
    while (ti < data.ticks.size() && data.ticks[ti].tick <= f.tick) {
      const ReplayTickInfo& t = data.ticks[ti++];
      if (t.timeline != "{}" && !t.timeline.empty()) {
        const json j = ParseTimelineEntry(t.timeline);
        if (j.is_object() && j.contains("phase") && j["phase"].is_string()) phase = j["phase"].get<std::string>();
        if (t.tick == f.tick) self = &t;
        else since.push_back(&t);
      }
      if (t.tick == f.tick && !self) self = &t;
    }
    const bool event = self && self->timeline != "{}" && !self->timeline.empty();
    const bool bad = mismatched.count(f.tick) > 0;
    const double time_s = self ? self->time_s : 0.0;
    s += "<section class=\"frame" + std::string(event ? " event" : "") + (bad ? " mismatch" : "") + "\" id=\"f-" + Tick6(f.tick) +
         "\" data-tick=\"" + std::to_string(f.tick) + "\" data-time=\"" + Seconds(time_s) + "\">\n<h3>tick " +
         std::to_string(f.tick) + " &#183; t = " + Seconds(time_s) + " s &#183; phase " + Escape(phase) +
         (f.hash_recorded() ? (f.hash_matches() ? "<span class=\"badge ok\">wrist hash ok</span>"
                                                : "<span class=\"badge bad\">wrist hash MISMATCH</span>")
                            : "<span class=\"badge none\">no recorded wrist hash</span>") +
         "</h3>\n" + HashTable(f) + "<div class=\"images\">";
    const std::pair<const std::string*, const char*> images[] = {
        {&f.wrist_rgb, "wrist camera, RGB"}, {&f.wrist_depth, "wrist camera, depth (colour map)"}, {&f.scene_rgb, "scene camera, RGB"}};
    for (const auto& [href, caption] : images) {
      if (href->empty()) continue;
      s += "<figure><img src=\"" + Escape(*href) + "\" alt=\"" + Escape(std::string(caption) + " at tick " + std::to_string(f.tick)) +
           image_size + " loading=\"lazy\"><figcaption>" + Escape(caption) + "</figcaption></figure>";
    }
    s += "</div>\n";
    if (const auto pictures = data.decision_pictures.find(f.tick); pictures != data.decision_pictures.end()) {
      s += "<div class=\"decision-pictures\">";
      for (const ReplayPicture& p : pictures->second) s += DecisionFigure("decision", p.caption, p.src);
      s += "</div>\n";
    }
    s += "<aside class=\"timeline\">";
    if (event) {
      s += "<strong>At this tick:</strong><ul>";
      for (const std::string& d : DescribeTimelineEntry(ParseTimelineEntry(self->timeline))) s += "<li>" + Escape(d) + "</li>";
      s += "</ul><pre>" + Escape(ParseTimelineEntry(self->timeline).dump(2)) + "</pre>";
    } else {
      s += "<span class=\"muted\">Nothing new at this tick.</span>";
    }
    if (!since.empty()) {
      s += "<strong>Since the previous frame:</strong><ul>";
      for (const ReplayTickInfo* t : since) {
        s += "<li>tick " + std::to_string(t->tick) + ": " + Escape(DescribeTimelineEntryLine(t->timeline)) + "</li>";
      }
      s += "</ul>";
    }
    s += "</aside>\n</section>\n";
  }
  if (data.frames.empty()) s += "<p class=\"muted\">No frame was written.</p>\n";
  s += "<script>" + std::string(kScript) + "</script>\n</body>\n</html>\n";
  return s;
}

}  // namespace irl::reports::html
