// The HTML report: renders the report's template context (a JSON value assembled by the report
// pipeline) into one self-contained index.html with kainjow-mustache (templates/report.html.mustache,
// templates/partials/*.mustache, templates/report.css).
//
// Escaping. Every value is inserted with {{ }} and therefore HTML-escaped, with exactly two exceptions,
// inserted raw with {{{ }}}:
//   - `css`                — filled here from templates/report.css (any `css` key of the context is replaced);
//   - `svg` of a figure    — the figure pipeline's inline <svg> markup (FIG.svg in controllers[].figures,
//                            controllers[].details[].figures, comparison.figures).
// Data URIs (`png`, `csv_href`, downloads[].href) are escaped like any value: base64 contains no character
// that HTML escaping changes, so they arrive intact.
//
// What render_report_html adds to (a copy of) the context before rendering:
//   - `css`: the stylesheet;
//   - `number` on every figure, counted in document order (each controller's figures, then its detail
//     figures, then the comparison figures), for the "Figure n." captions;
//   - `has_<key>` (bool) beside every array-valued `<key>` of every object, unless the context already has
//     it: mustache has no "if non-empty", and `{{#list}}` iterates;
//   - `any_mathieu`, `any_bifurcations` (bool, top level): some controller has a Mathieu check / a
//     bifurcation row;
//   - `source_class` on each parameter row ("paper", "ours" or "default", from `source`) unless given;
//   - in each figure's SVG: its element ids (and the url(#…)/href="#…" that refer to them) are prefixed
//     with "f<number>-", because Cairo writes the same ids (clip1, image5, glyph0-1, …) into every file and
//     inline SVGs share one document; the XML declaration is dropped; role="img" and aria-label (the alt
//     text) are added to the root <svg>.
//
// Conversion to mustache data: objects → objects, arrays → lists, strings → strings except "" → false (so
// `{{#svg}}` skips an empty one, as in other mustache implementations), numbers → their shortest
// round-trip text (integers without a decimal point), bools → bools, null → false.
//
// Keys beginning with "partials/" are reserved: the partials are registered under
// "partials/<file stem>" and are included as {{> partials/figure}}.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace whirl {

// A template that is missing, unreadable or malformed: bad input (exit status 2); what() begins with
// file:line:column where there is one.
class TemplateError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Loads and checks every template (main, partials, stylesheet) without rendering, so that a broken
// template is reported before any computation. Throws TemplateError.
void check_templates(const std::filesystem::path& template_dir);

// Renders template_dir/report.html.mustache with every template_dir/partials/*.mustache and
// template_dir/report.css. Throws TemplateError naming the file for a missing or unreadable file, a
// malformed template (e.g. an unclosed section), or a partial that a template includes but that does not
// exist, and when the rendered page has an external reference (external_references below: a template may not
// make index.html depend on the network or a file beside it). The output depends only on the context and the
// template files (no time, no environment).
std::string render_report_html(const nlohmann::json& context, const std::filesystem::path& template_dir);

// Every reference a self-contained page must not have, in document order: each `http:`, `https:` or
// protocol-relative `//` URL in a src=, href= (also xlink:href=), srcset=, url( or @import, and the src of
// every <img> that is not a `data:` URI (an <img> without src is listed as "<img> without src").
// Matching is case-insensitive; an <img src="http://x"> is listed once.
std::vector<std::string> external_references(const std::string& html);

}  // namespace whirl
