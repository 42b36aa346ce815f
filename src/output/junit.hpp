// junit.xml: the report's checks as JUnit test cases, the format CI systems (GitLab, Jenkins, GitHub
// test-report actions) show on a commit's page — one test case per check in summary.json's "status"
// (each paper onset against its tolerance, the delay, each stated regime). A failed check is a
// <failure> carrying the numbers, and so is an expected failure that passed; an expected failure is <skipped>
// with the study's reason, as is a check that could not be compared. Each test case's time is the wall time
// of the sweeps that decided it (summary.json's provenance.check_seconds), 0 when absent.
#pragma once

#include <string>

#include <nlohmann/json_fwd.hpp>

namespace whirl {

std::string junit_xml(const nlohmann::json& summary);

// Text safe in XML character data and attribute values (&, <, >, ", ' escaped; control characters dropped).
std::string junit_escape(const std::string& text);

}  // namespace whirl
