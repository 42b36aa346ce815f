#!/usr/bin/env python3
"""summary.json of a rendered report validates against docs/summary.schema.json, and the schema rejects
summaries that break it (a required key missing, a wrong type, an unknown class or verdict).

Usage: summary_schema_test.py WHIRL_BINARY SOURCE_DIR
Renders reports/quick.toml into a temporary folder. Exits 77 (skipped) when python3-jsonschema is missing.
"""
import copy
import json
import os
import subprocess
import sys
import tempfile

try:
    import jsonschema
except ImportError:
    print("skipped: python3-jsonschema is not installed (scripts/setup installs it)")
    sys.exit(77)


def main():
    whirl, source = sys.argv[1], sys.argv[2]
    with open(os.path.join(source, "docs", "summary.schema.json"), encoding="utf-8") as f:
        schema = json.load(f)
    validator_class = jsonschema.validators.validator_for(schema)
    validator_class.check_schema(schema)  # the schema itself is valid JSON Schema
    validator = validator_class(schema)

    with tempfile.TemporaryDirectory(prefix="whirl-schema-") as tmp:
        out = os.path.join(tmp, "quick")
        run = subprocess.run([whirl, "report", os.path.join(source, "reports", "quick.toml"), "--out", out,
                              "--jobs", "2"], capture_output=True, text=True)
        if run.returncode != 0:
            print("whirl report failed with status", run.returncode, run.stderr)
            return 1
        with open(os.path.join(out, "summary.json"), encoding="utf-8") as f:
            summary = json.load(f)

    failures = []
    errors = sorted(validator.iter_errors(summary), key=lambda e: list(e.path))
    for e in errors:
        failures.append("summary.json does not match docs/summary.schema.json at %s: %s" % (e.json_path, e.message))

    # The schema must be able to fail: each of these breaks it in one place.
    first = next(iter(summary["controllers"]))
    def broken(change):
        s = copy.deepcopy(summary)
        change(s)
        return s
    mutations = {
        "controllers removed": broken(lambda s: s.pop("controllers")),
        "onset.up as a string": broken(lambda s: s["controllers"][first]["onset"].__setitem__("up", "0.42")),
        "onset.down missing": broken(lambda s: s["controllers"][first]["onset"].pop("down")),
        "unknown class in an interval": broken(
            lambda s: s["controllers"][first]["intervals"][0].__setitem__("class", "period-two")),
        "unknown claim verdict": broken(lambda s: s["comparison"]["claims"][0].__setitem__("verdict", "maybe")),
        "provenance.threads zero": broken(lambda s: s["provenance"].__setitem__("threads", 0)),
        "an unknown overall status": broken(lambda s: s["status"].__setitem__("overall", "ok")),
        "schema_version missing": broken(lambda s: s.pop("schema_version")),
        "an unknown finding id": broken(lambda s: s["findings"][0].__setitem__("id", "misc")),
        "seven findings": broken(lambda s: s.__setitem__("findings", s["findings"] + [s["findings"][0]] * 6)),
        "a map without its key": broken(lambda s: s["maps"][0].pop("key")),
        "a map onset as a string": broken(
            lambda s: s["maps"][0]["onset"][s["maps"][0]["directions"][0]][0].__setitem__("onset", "0.7")),
        "maps removed": broken(lambda s: s.pop("maps")),
        "an unknown attribution verdict": broken(
            lambda s: s.__setitem__("onset_attribution", dict(s["onset_attribution"] or {}, verdict="gain"))),
    }
    for name, bad in mutations.items():
        if validator.is_valid(bad):
            failures.append("the schema accepts a summary with " + name)
    # Readers must ignore keys they do not know (newer versions add keys), but whirl documents every key it
    # writes: a top-level key the schema does not name fails here until it is described.
    extra = sorted(set(summary) - set(schema["properties"]))
    if extra:
        failures.append("top-level keys not described in docs/summary.schema.json: " + ", ".join(extra))

    for f in failures:
        print("FAIL:", f)
    print("%d schema errors, %d mutations checked" % (len(errors), len(mutations)))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
