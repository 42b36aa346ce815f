#include "render/svg_text.hpp"

#include <cmath>
#include <cstdio>

#include "base/number_text.hpp"

namespace whirl {
namespace {

std::string num(double v) { return trimmed_fixed(v, 3); }

std::string hex(const Colour& c) {
  char buf[8];
  auto ch = [](double v) { return static_cast<unsigned>(std::lround(std::fmax(0, std::fmin(1, v)) * 255)); };
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", ch(c.r), ch(c.g), ch(c.b));
  return buf;
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string svg_text_elements(const std::vector<CollectedText>& texts) {
  std::string out = "<g id=\"whirl-text\" xml:space=\"preserve\">\n";
  for (const auto& t : texts) {
    out += "<text font-family=\"" + xml_escape(t.family) + ", sans-serif\" fill=\"" + hex(t.colour) + "\"";
    if (t.colour.a < 1) out += " fill-opacity=\"" + num(t.colour.a) + "\"";
    out += " transform=\"translate(" + num(t.x) + " " + num(t.y) + ")";
    if (t.angle_deg != 0) out += " rotate(" + num(t.angle_deg) + ")";
    out += "\">";
    for (const auto& r : t.runs)
      out += "<tspan x=\"" + num(r.x) + "\" y=\"" + num(r.y) + "\" font-size=\"" + num(r.size) + "\">" +
             xml_escape(r.text) + "</tspan>";
    out += "</text>\n";
  }
  return out + "</g>\n";
}

}  // namespace

std::string insert_svg_text(std::string svg, const std::vector<CollectedText>& texts) {
  auto pos = svg.rfind("</svg>");
  if (pos == std::string::npos) return svg;
  svg.insert(pos, svg_text_elements(texts));
  return svg;
}

}  // namespace whirl
