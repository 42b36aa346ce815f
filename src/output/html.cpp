#include "output/html.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <stdexcept>

#include <kainjow/mustache.hpp>

#include "base/strings.hpp"

namespace whirl {
namespace {

namespace fs = std::filesystem;
namespace mustache = kainjow::mustache;
using nlohmann::json;

constexpr const char* kMainTemplate = "report.html.mustache";
constexpr const char* kStylesheet = "report.css";
constexpr const char* kPartialsDir = "partials";
constexpr const char* kPartialKeyPrefix = "partials/";

std::string read_text(const fs::path& path, const char* what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw TemplateError(path.string() + ": cannot read the " + what);
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw TemplateError(path.string() + ": cannot read the " + what);
  return ss.str();
}

// kainjow reports "Unclosed section \"x\" at 1234" with a byte offset; users want file:line:column.
std::string located_error(const fs::path& path, const std::string& text, const std::string& message) {
  static const std::regex at_offset(R"((.*) at ([0-9]+)$)");
  std::smatch m;
  if (!std::regex_match(message, m, at_offset)) return path.string() + ": " + message;
  const std::size_t offset = std::min<std::size_t>(std::stoull(m[2].str()), text.size());
  const auto line = 1 + std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n');
  const std::size_t line_start = text.rfind('\n', offset == 0 ? 0 : offset - 1);
  const std::size_t column = line_start == std::string::npos || offset == 0 ? offset + 1 : offset - line_start;
  return path.string() + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + m[1].str();
}

struct TemplateFile {
  fs::path path;
  std::string text;
};

// kainjow takes "{{title</p> … {{x}}" as one long tag and renders a broken page: a tag (other than a
// comment) must close on its own line, before the next "{{".
void check_tags_close(const TemplateFile& t) {
  if (t.text.find("{{=") != std::string::npos) return;  // custom delimiters: leave it to the parser
  for (std::size_t open = t.text.find("{{"); open != std::string::npos;) {
    const std::size_t close = t.text.find("}}", open + 2);
    const bool comment = t.text.compare(open + 2, 1, "!") == 0;
    const std::size_t next_open = t.text.find("{{", open + 2);
    const std::size_t newline = t.text.find('\n', open);
    if (close == std::string::npos || (next_open != std::string::npos && next_open < close) ||
        (!comment && newline != std::string::npos && newline < close))
      throw TemplateError(located_error(
          t.path, t.text,
          "unclosed tag \"" + t.text.substr(open, std::min<std::size_t>(20, t.text.find_first_of("\n", open) - open)) +
              "\" (no }} after it) at " + std::to_string(open)));
    open = t.text.find("{{", close + 2);
  }
}

TemplateFile load_template(const fs::path& path) {
  TemplateFile t{path, read_text(path, "template")};
  check_tags_close(t);
  const mustache::mustache parsed{t.text};
  if (!parsed.is_valid()) throw TemplateError(located_error(path, t.text, parsed.error_message()));
  return t;
}

// kainjow renders an unknown partial as nothing; a typo in a template should fail instead.
void check_partial_references(const TemplateFile& t, const std::map<std::string, TemplateFile>& partials,
                              const fs::path& template_dir) {
  for (std::size_t pos = t.text.find("{{>"); pos != std::string::npos; pos = t.text.find("{{>", pos + 3)) {
    const std::size_t end = t.text.find("}}", pos);
    if (end == std::string::npos) continue;  // the parser has already rejected it
    const std::string name = trim(t.text.substr(pos + 3, end - pos - 3));
    if (partials.count(name) != 0) continue;
    const std::string problem =
        name.rfind(kPartialKeyPrefix, 0) == 0
            ? "there is no " + (template_dir / kPartialsDir / (name.substr(9) + ".mustache")).string()
            : "a partial named partials/<stem> is expected (the file partials/<stem>.mustache)";
    throw TemplateError(located_error(
        t.path, t.text, "includes the partial \"" + name + "\", but " + problem + " at " + std::to_string(pos)));
  }
}

std::map<std::string, TemplateFile> load_partials(const fs::path& template_dir) {
  std::map<std::string, TemplateFile> partials;
  const fs::path dir = template_dir / kPartialsDir;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return partials;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (!entry.is_regular_file() || entry.path().extension() != ".mustache") continue;
    partials.emplace(kPartialKeyPrefix + entry.path().stem().string(), load_template(entry.path()));
  }
  return partials;
}

// A number on the page as summary.json spells it (JSON's shortest round trip, 1.0 as "1.0"), with the symbols
// NaN and ∞ for the values JSON cannot hold. Not base/number_text's round_trip_text, which writes "1" and "nan":
// the page must show the JSON's own text.
std::string page_number_text(const json& j) {
  if (j.is_number_integer() || j.is_number_unsigned()) return j.dump();
  const double v = j.get<double>();
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "∞" : "−∞";
  return j.dump();  // shortest text that reads back to the same double
}

mustache::data to_data(const json& j, const std::string& where) {
  switch (j.type()) {
    case json::value_t::object: {
      mustache::data d{mustache::data::type::object};
      for (const auto& [key, value] : j.items()) {
        if (key.rfind(kPartialKeyPrefix, 0) == 0)
          throw std::runtime_error("report template context: the key \"" + where + key +
                                   "\" is reserved for the template partials");
        d[key] = to_data(value, where + key + ".");
        const std::string has_key = "has_" + key;
        if (value.is_array() && !j.contains(has_key)) d[has_key] = mustache::data{!value.empty()};
      }
      return d;
    }
    case json::value_t::array: {
      mustache::data d{mustache::data::type::list};
      for (const auto& value : j) d.push_back(to_data(value, where));
      return d;
    }
    case json::value_t::string: {
      const auto& s = j.get_ref<const std::string&>();
      if (s.empty()) return mustache::data{false};
      return mustache::data{s};
    }
    case json::value_t::boolean: return mustache::data{j.get<bool>()};
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float: return mustache::data{page_number_text(j)};
    default:  // null, discarded, binary
      return mustache::data{false};
  }
}

bool starts_at(const std::string& s, std::size_t i, std::string_view pattern) {
  return s.compare(i, pattern.size(), pattern) == 0;
}

// Makes one figure's SVG safe to sit beside others in one document (see html.hpp).
std::string scope_svg(const std::string& svg, const std::string& prefix, const std::string& alt) {
  std::size_t begin = svg.find("<svg");
  if (begin == std::string::npos) begin = 0;  // not ours to judge: insert as given
  std::string out;
  out.reserve(svg.size() - begin + 256);
  for (std::size_t i = begin; i < svg.size();) {
    if (starts_at(svg, i, "url(#")) {
      out += "url(#" + prefix;
      i += 5;
    } else if (starts_at(svg, i, "href=\"#")) {
      out += "href=\"#" + prefix;
      i += 7;
    } else if (starts_at(svg, i, "id=\"") && i > 0 && std::isspace(static_cast<unsigned char>(svg[i - 1]))) {
      out += "id=\"" + prefix;
      i += 4;
    } else {
      out += svg[i++];
    }
  }
  if (starts_at(out, 0, "<svg") && out.size() > 4 && std::isspace(static_cast<unsigned char>(out[4]))) {
    // Inline SVG in HTML needs no namespace declarations (the HTML parser supplies them), and dropping
    // them keeps the page free of anything that even looks like an external URL.
    for (const char* declaration :
         {" xmlns=\"http://www.w3.org/2000/svg\"", " xmlns:xlink=\"http://www.w3.org/1999/xlink\""}) {
      const std::size_t at = out.find(declaration);
      if (at != std::string::npos && at < out.find('>')) out.erase(at, std::string(declaration).size());
    }
    const std::size_t root_end = out.find('>');
    if (out.substr(0, root_end).find("aria-label") == std::string::npos) {
      std::string attrs = " role=\"img\"";
      if (!alt.empty()) attrs += " aria-label=\"" + mustache::html_escape(alt) + "\"";
      out.insert(4, attrs);
    }
  }
  return out;
}

void prepare_figures(json& figures, int& number) {
  if (!figures.is_array()) return;
  for (auto& fig : figures) {
    if (!fig.is_object()) continue;
    ++number;  // scopes the SVG's ids; the shown number is the report's ("R3") when the context gives one
    if (!fig.contains("number")) fig["number"] = number;
    const auto svg = fig.find("svg");
    if (svg != fig.end() && svg->is_string() && !svg->get_ref<const std::string&>().empty()) {
      const std::string alt = fig.value("alt", std::string{});
      std::string prefix("f");  // built by append: GCC 12's -Wrestrict misfires on "f" + string
      prefix.append(std::to_string(number)).append("-");
      *svg = scope_svg(svg->get_ref<const std::string&>(), prefix, alt);
    }
  }
}

std::string source_class(const std::string& source) {
  if (source.rfind("paper", 0) == 0) return "paper";
  if (source.find("ours") != std::string::npos || source.find("calibrated") != std::string::npos) return "ours";
  return "default";
}

// The derived keys html.hpp promises, on a copy of the caller's context.
json prepare_context(const json& context, std::string css) {
  if (!context.is_object()) throw std::runtime_error("report template context: expected a JSON object");
  json ctx = context;
  ctx["css"] = std::move(css);

  int number = 0;
  bool any_mathieu = false;
  bool any_bifurcations = false;
  // Mustache resolves a missing key in the enclosing objects: a detail without `figures` would show
  // its controller's. Every list the templates iterate is therefore present, if empty.
  const auto ensure = [](json& object, const char* key, json value) {
    if (object.is_object() && !object.contains(key)) object[key] = std::move(value);
  };
  // The page shows the comparison before the controllers: number in that order.
  if (auto comparison = ctx.find("comparison"); comparison != ctx.end() && comparison->is_object())
    if (auto f = comparison->find("figures"); f != comparison->end()) prepare_figures(*f, number);
  if (auto controllers = ctx.find("controllers"); controllers != ctx.end() && controllers->is_array()) {
    for (auto& c : *controllers) {
      if (!c.is_object()) continue;
      for (const char* key : {"figures", "details", "bifurcations"}) ensure(c, key, json::array());
      ensure(c, "mathieu", nullptr);
      if (c["details"].is_array())
        for (auto& d : c["details"]) ensure(d, "figures", json::array());
      if (auto f = c.find("figures"); f != c.end()) prepare_figures(*f, number);
      if (auto details = c.find("details"); details != c.end() && details->is_array())
        for (auto& d : *details)
          if (d.is_object())
            if (auto f = d.find("figures"); f != d.end()) prepare_figures(*f, number);
      if (auto m = c.find("mathieu"); m != c.end() && m->is_object()) any_mathieu = true;
      if (auto b = c.find("bifurcations"); b != c.end() && b->is_array() && !b->empty()) any_bifurcations = true;
    }
  }
  if (auto comparison = ctx.find("comparison"); comparison != ctx.end() && comparison->is_object()) {
    for (const char* key : {"figures", "intervals"}) ensure(*comparison, key, json::array());
  }
  // The maps section follows the controllers (docs/maps.md).
  if (auto maps = ctx.find("maps"); maps != ctx.end() && maps->is_object())
    if (auto f = maps->find("figures"); f != maps->end()) prepare_figures(*f, number);
  if (!ctx.contains("any_mathieu")) ctx["any_mathieu"] = any_mathieu;
  if (!ctx.contains("any_bifurcations")) ctx["any_bifurcations"] = any_bifurcations;

  if (auto params = ctx.find("parameters"); params != ctx.end() && params->is_array())
    for (auto& p : *params)
      if (p.is_object() && !p.contains("source_class")) p["source_class"] = source_class(p.value("source", ""));
  return ctx;
}

std::string lower(std::string s) {
  for (auto& ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return s;
}

bool is_external(const std::string& value_lower) {
  const std::string url_lower = trim(value_lower);
  return starts_at(url_lower, 0, "http:") || starts_at(url_lower, 0, "https:") || starts_at(url_lower, 0, "//");
}

bool is_name_char(char ch) { return std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_'; }

// The value that starts at `pos` (after `=` or `(`): quoted, or up to whitespace/'>' (or ')' in CSS).
std::pair<std::size_t, std::size_t> value_span(const std::string& s, std::size_t pos, bool css) {
  while (pos < s.size() && std::isspace(static_cast<unsigned char>(s[pos]))) ++pos;
  if (pos < s.size() && (s[pos] == '"' || s[pos] == '\'')) {
    const std::size_t end = s.find(s[pos], pos + 1);
    return {pos + 1, end == std::string::npos ? s.size() : end};
  }
  std::size_t end = pos;
  while (end < s.size() && !std::isspace(static_cast<unsigned char>(s[end])) && s[end] != '>' &&
         !(css && (s[end] == ')' || s[end] == ';')))
    ++end;
  return {pos, end};
}

struct Reference {
  std::size_t position;
  std::string url;
};

}  // namespace

void check_templates(const std::filesystem::path& template_dir) {
  const TemplateFile main = load_template(template_dir / kMainTemplate);
  const std::map<std::string, TemplateFile> partials = load_partials(template_dir);
  check_partial_references(main, partials, template_dir);
  for (const auto& [name, partial] : partials) check_partial_references(partial, partials, template_dir);
  read_text(template_dir / kStylesheet, "stylesheet");
}

std::string render_report_html(const nlohmann::json& context, const std::filesystem::path& template_dir) {
  const TemplateFile main = load_template(template_dir / kMainTemplate);
  const std::map<std::string, TemplateFile> partials = load_partials(template_dir);
  check_partial_references(main, partials, template_dir);
  for (const auto& [name, partial] : partials) check_partial_references(partial, partials, template_dir);

  mustache::data data = to_data(prepare_context(context, read_text(template_dir / kStylesheet, "stylesheet")), "");
  for (const auto& [name, partial] : partials) {
    const std::string text = partial.text;
    data[name] = mustache::data{mustache::partial{[text] { return text; }}};
  }

  mustache::mustache tmpl{main.text};
  std::string html = tmpl.render(data);
  if (!tmpl.is_valid()) throw std::runtime_error(main.path.string() + ": rendering failed: " + tmpl.error_message());
  // The page is read offline and alone: a template that makes it refer outside itself is bad input.
  const std::vector<std::string> outside = external_references(html);
  if (!outside.empty())
    throw TemplateError(main.path.string() + ": the rendered page refers outside itself (" + outside.front() +
                        "); index.html must be self-contained (inline, or data: URIs)");
  return html;
}

std::vector<std::string> external_references(const std::string& html) {
  const std::string s = lower(html);
  std::vector<Reference> found;

  // src=, href= (also xlink:href=), srcset=: an attribute name, not the end of data-src= or a word in text.
  for (const std::string_view attr : {"src", "href", "srcset"}) {
    for (std::size_t pos = s.find(attr); pos != std::string::npos; pos = s.find(attr, pos + 1)) {
      if (pos > 0 && is_name_char(s[pos - 1])) continue;
      std::size_t eq = pos + attr.size();
      while (eq < s.size() && std::isspace(static_cast<unsigned char>(s[eq]))) ++eq;
      if (eq >= s.size() || s[eq] != '=') continue;
      const auto [b, e] = value_span(s, eq + 1, false);
      const std::string url = s.substr(b, e - b);
      if (attr == "srcset") {
        // "a.png 1x, http://x/b.png 2x": every candidate counts.
        std::istringstream candidates(url);
        for (std::string item; std::getline(candidates, item, ',');) {
          std::istringstream words(item);
          std::string first;
          words >> first;
          if (is_external(first)) found.push_back({b, first});
        }
      } else if (is_external(url)) {
        found.push_back({b, html.substr(b, e - b)});
      }
    }
  }
  // url(...) and @import "..." / @import url(...).
  for (std::size_t pos = s.find("url("); pos != std::string::npos; pos = s.find("url(", pos + 1)) {
    if (pos > 0 && is_name_char(s[pos - 1])) continue;
    const auto [b, e] = value_span(s, pos + 4, true);
    if (is_external(s.substr(b, e - b))) found.push_back({b, html.substr(b, e - b)});
  }
  for (std::size_t pos = s.find("@import"); pos != std::string::npos; pos = s.find("@import", pos + 1)) {
    std::size_t v = pos + 7;
    while (v < s.size() && std::isspace(static_cast<unsigned char>(s[v]))) ++v;
    if (starts_at(s, v, "url(")) continue;  // counted as url( above
    const auto [b, e] = value_span(s, v, true);
    if (is_external(s.substr(b, e - b))) found.push_back({b, html.substr(b, e - b)});
  }
  // Every <img> must carry its picture: src="data:…".
  for (std::size_t pos = s.find("<img"); pos != std::string::npos; pos = s.find("<img", pos + 1)) {
    if (pos + 4 < s.size() && is_name_char(s[pos + 4])) continue;  // <imgfoo>
    const std::size_t tag_end = std::min(s.find('>', pos), s.size());
    std::size_t src = std::string::npos;
    for (std::size_t p = s.find("src", pos); p != std::string::npos && p < tag_end; p = s.find("src", p + 1)) {
      std::size_t eq = p + 3;
      while (eq < tag_end && std::isspace(static_cast<unsigned char>(s[eq]))) ++eq;
      if (!is_name_char(s[p - 1]) && eq < tag_end && s[eq] == '=') {
        src = eq + 1;
        break;
      }
    }
    if (src == std::string::npos) {
      found.push_back({pos, "<img> without src"});
      continue;
    }
    const auto [b, e] = value_span(s, src, false);
    const std::string url = s.substr(b, e - b);
    if (starts_at(trim(url), 0, "data:") || is_external(url)) continue;  // http ones are already listed
    found.push_back({b, html.substr(b, e - b)});
  }

  std::stable_sort(found.begin(), found.end(),
                   [](const Reference& a, const Reference& b) { return a.position < b.position; });
  std::vector<std::string> urls;
  urls.reserve(found.size());
  for (auto& r : found) urls.push_back(std::move(r.url));
  return urls;
}

}  // namespace whirl
