// The frame every report page shares (report.html of a run, a suite, a protocol): the
// document head with its inline CSS, the footer, and the small inline pieces (outcome badge,
// link, section heading, element ids). Pages are self-contained: no network, no script.
#pragma once

#include <string>

#include "reports/svg_plot.h"

namespace irl::reports::html {

// Escapes & < > " ' for HTML text and attribute values (the same rule as the SVG plots').
using svg::Escape;

// "<!DOCTYPE html>" up to and including "<body>\n": the head with the title and the CSS.
std::string PageOpen(const std::string& title);

// The footer naming the page's source file(s), then "</body></html>".
std::string PageClose(const std::string& source);

// <span class="badge passed|failed|error">OUTCOME</span>; any outcome other than passed or
// error is drawn as failed. id: the span's id (empty = none).
std::string Badge(const std::string& outcome, const std::string& id = "");

// <a href="href">text</a>, both escaped. id: the anchor's id (empty = none).
std::string Link(const std::string& href, const std::string& text, const std::string& id = "");

// "<section id="id"><h2>heading</h2>\n"; heading is trusted markup.
std::string SectionOpen(const std::string& id, const std::string& heading);

// text as an id fragment: letters and digits lower-cased, anything else "-".
std::string Slug(const std::string& text);

// The plot's <svg> element with id="id" as its first attribute.
std::string PlotWithId(std::string svg_element, const std::string& id);

}  // namespace irl::reports::html
