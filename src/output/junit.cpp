#include "output/junit.hpp"

#include <nlohmann/json.hpp>

#include "base/number_text.hpp"

namespace whirl {

std::string junit_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      case '\n': out += "&#10;"; break;
      case '\t': out += "&#9;"; break;
      default:
        // XML 1.0 forbids the other C0 controls even as references.
        if (static_cast<unsigned char>(c) >= 0x20) out += c;
    }
  }
  return out;
}

namespace {

std::string text_of(const nlohmann::json& j, const char* key, const std::string& fallback = "") {
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : fallback;
}

}  // namespace

std::string junit_xml(const nlohmann::json& summary) {
  const nlohmann::json none = nlohmann::json::array();
  const nlohmann::json& checks = summary.contains("status") && summary["status"].is_object() &&
                                         summary["status"].contains("checks") && summary["status"]["checks"].is_array()
                                     ? summary["status"]["checks"]
                                     : none;
  const std::string study = summary.contains("study") ? text_of(summary["study"], "name", "study") : "study";
  const nlohmann::json none_seconds = nlohmann::json::object();
  const nlohmann::json& check_seconds = summary.contains("provenance") && summary["provenance"].is_object() &&
                                                summary["provenance"].contains("check_seconds") &&
                                                summary["provenance"]["check_seconds"].is_object()
                                            ? summary["provenance"]["check_seconds"]
                                            : none_seconds;
  int failures = 0, skipped = 0;
  double total_seconds = 0.0;
  std::string cases;
  for (const nlohmann::json& c : checks) {
    const std::string status = text_of(c, "status");
    const std::string kind = text_of(c, "kind", "check");
    const auto seconds_it = check_seconds.find(text_of(c, "id"));
    const double seconds =
        seconds_it != check_seconds.end() && seconds_it->is_number() ? seconds_it->get<double>() : 0.0;
    total_seconds += seconds;
    cases += "    <testcase classname=\"" + junit_escape("whirl." + study + "." + kind) + "\" name=\"" +
             junit_escape(text_of(c, "name", text_of(c, "id"))) + "\" time=\"" + fixed(seconds, 3) + "\">\n";
    if (status == "fail" || status == "unexpected-pass") {
      ++failures;
      cases += "      <failure type=\"" + junit_escape(status == "fail" ? kind : status) + "\" message=\"" +
               junit_escape(text_of(c, "detail")) + "\">" +
               junit_escape(text_of(c, "id") + ": " + text_of(c, "detail")) + "</failure>\n";
    } else if (status == "expected-fail") {
      ++skipped;
      cases += "      <skipped message=\"" +
               junit_escape("expected failure: " + text_of(c, "expected_failure") + " (" + text_of(c, "detail") + ")") +
               "\"/>\n";
    } else if (status != "pass") {
      ++skipped;
      cases += "      <skipped message=\"" + junit_escape(text_of(c, "detail", "not compared")) + "\"/>\n";
    } else {
      cases += "      <system-out>" + junit_escape(text_of(c, "detail")) + "</system-out>\n";
    }
    cases += "    </testcase>\n";
  }
  const std::string counts = "tests=\"" + std::to_string(checks.size()) + "\" failures=\"" + std::to_string(failures) +
                             "\" errors=\"0\" skipped=\"" + std::to_string(skipped) + "\" time=\"" +
                             fixed(total_seconds, 3) + "\"";
  const std::string timestamp = summary.contains("provenance") ? text_of(summary["provenance"], "date") : std::string();
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"whirl\" " + counts +
         ">\n  <testsuite name=\"" + junit_escape("whirl." + study) + "\" " + counts +
         (timestamp.empty() ? "" : " timestamp=\"" + junit_escape(timestamp) + "\"") + ">\n" + cases +
         "  </testsuite>\n</testsuites>\n";
}

}  // namespace whirl
