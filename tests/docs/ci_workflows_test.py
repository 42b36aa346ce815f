#!/usr/bin/env python3
"""The shipped CI workflows (docs/ci/github-actions.yml, docs/ci/gitlab-ci.yml) are valid YAML of the shape
their CI systems read, run the gates in the documented way (render with --check, diff against the committed
reference whatever --check returned, keep the report, write the digests), and every whirl command they run
exists with the options they pass (checked against `whirl SUBCOMMAND --help`), on paths that exist.
The README's GitHub Actions snippet runs its diff step with `if: always()` too.

Usage: ci_workflows_test.py WHIRL_BINARY SOURCE_DIR
Exits 77 (skipped) when python3-yaml is missing.
"""
import os
import re
import shlex
import subprocess
import sys

try:
    import yaml
except ImportError:
    print("skipped: python3-yaml is not installed (scripts/setup installs it)")
    sys.exit(77)

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


def commands(lines):
    """Each shell command of the lines (split at ;, &&, ||, |), as tokens without redirections."""
    out = []
    for line in lines:
        lexer = shlex.shlex(line, posix=True, punctuation_chars=";&|<>")
        lexer.whitespace_split = True
        current, skip_next = [], False
        for token in lexer:
            if skip_next:
                skip_next = False
                continue
            if set(token) <= set(";&|"):
                if current:
                    out.append(current)
                current = []
            elif set(token) <= set("<>"):
                skip_next = True  # the redirection's target
            else:
                current.append(token)
        if current:
            out.append(current)
    return out


def whirl_calls(lines):
    for tokens in commands(lines):
        for i, t in enumerate(tokens):
            if os.path.basename(t) == "whirl" and i + 1 < len(tokens):
                yield t, tokens[i + 1], tokens[i + 2:]
                break


help_cache = {}


def check_whirl_call(where, binary, subcommand, arguments, whirl, source):
    check(binary == "build/src/cli/whirl", f"{where}: whirl is run as {binary}, not the build's build/src/cli/whirl")
    if subcommand not in help_cache:
        run = subprocess.run([whirl, subcommand, "--help"], capture_output=True, text=True)
        help_cache[subcommand] = run.stdout if run.returncode == 0 else None
    text = help_cache[subcommand]
    check(text is not None, f"{where}: `whirl {subcommand}` is not a whirl command")
    if text is None:
        return
    for a in arguments:
        if a.startswith("--"):
            option = a.split("=", 1)[0]
            check(re.search(re.escape(option) + r"\b", text) is not None,
                  f"{where}: `whirl {subcommand}` has no option {option}")
    # Positional inputs (a study, a reference folder) must exist in the repository; outputs are --out's.
    positional, skip = [], False
    for a in arguments:
        if skip:
            skip = False
        elif a.startswith("--"):
            skip = a in ("--out", "--jobs", "--set", "--format", "--tolerance", "--templates")
        else:
            positional.append(a)
    inputs = positional[:1] if subcommand == "report" else positional[:1] if subcommand == "diff" else []
    for p in inputs:
        check(os.path.exists(os.path.join(source, p)), f"{where}: `whirl {subcommand}` reads {p}, which does not exist")


def github(path, whirl, source):
    with open(path, encoding="utf-8") as f:
        workflow = yaml.safe_load(f)
    check(isinstance(workflow, dict), f"{path}: not a YAML mapping")
    # PyYAML reads the bare key `on` as the boolean True.
    check("on" in workflow or True in workflow, f"{path}: no `on:` trigger")
    jobs = workflow.get("jobs") or {}
    check(len(jobs) >= 1, f"{path}: no jobs")
    seen = {"check": False, "diff_always": False, "artifact": False, "summary": False, "tests": False}
    for name, job in jobs.items():
        check("runs-on" in job, f"{path}: job {name} has no runs-on")
        for number, step in enumerate(job.get("steps", []), 1):
            where = f"{path}: job {name}, step {number}"
            check("run" in step or "uses" in step, f"{where}: neither run nor uses")
            run = step.get("run", "")
            always = "always()" in str(step.get("if", ""))
            for binary, sub, args in whirl_calls(run.splitlines()):
                check_whirl_call(where, binary, sub, args, whirl, source)
                if sub == "report" and "--check" in args:
                    seen["check"] = True
                if sub == "diff":
                    seen["diff_always"] = always
            if "scripts/test" in run:
                seen["tests"] = True
            if "GITHUB_STEP_SUMMARY" in run and "summary.md" in run and "diff.md" in run:
                seen["summary"] = always
            if str(step.get("uses", "")).startswith("actions/upload-artifact"):
                seen["artifact"] = always and "reports/quick" in str(step.get("with", {}).get("path", ""))
    check(seen["tests"], f"{path}: no step runs scripts/test")
    check(seen["check"], f"{path}: no step runs whirl report --check")
    check(seen["diff_always"], f"{path}: the whirl diff step does not run with if: always()")
    check(seen["summary"], f"{path}: no if: always() step writes summary.md and diff.md to $GITHUB_STEP_SUMMARY")
    check(seen["artifact"], f"{path}: no if: always() upload-artifact step keeps reports/quick")


def gitlab(path, whirl, source):
    with open(path, encoding="utf-8") as f:
        pipeline = yaml.safe_load(f)
    check(isinstance(pipeline, dict), f"{path}: not a YAML mapping")
    jobs = {k: v for k, v in pipeline.items() if isinstance(v, dict) and "script" in v}
    check(len(jobs) >= 1, f"{path}: no job with a script")
    for name, job in jobs.items():
        script = job["script"]
        check(isinstance(script, list) and all(isinstance(s, str) for s in script),
              f"{path}: job {name}: script is not a list of strings")
        calls = list(whirl_calls(script))
        for binary, sub, args in calls:
            check_whirl_call(f"{path}: job {name}", binary, sub, args, whirl, source)
        check(any(s == "report" and "--check" in a for _, s, a in calls), f"{path}: job {name}: no whirl report --check")
        check(any(s == "diff" for _, s, a in calls), f"{path}: job {name}: no whirl diff")
        # The diff runs whatever --check returned: the report's status is kept, not allowed to stop the job.
        report_line = next((s for s in script if "whirl report" in s), "")
        check("||" in report_line, f"{path}: job {name}: the report line stops the job before the diff ({report_line})")
        check(any("scripts/test" in s for s in script), f"{path}: job {name}: does not run scripts/test")
        artifacts = job.get("artifacts", {})
        check(artifacts.get("when") == "always", f"{path}: job {name}: artifacts are not kept `when: always`")
        check(any("reports/quick" in p for p in artifacts.get("paths", [])), f"{path}: job {name}: no report artifact")
        check(artifacts.get("reports", {}).get("junit") == "reports/quick/junit.xml",
              f"{path}: job {name}: junit.xml is not the test report")


def readme(path):
    with open(path, encoding="utf-8") as f:
        lines = f.read().splitlines()
    diff_steps = [i for i, l in enumerate(lines) if re.search(r"run: whirl diff", l)]
    check(diff_steps, f"{path}: no `run: whirl diff` step in the CI snippet")
    for i in diff_steps:
        check(i > 0 and "if: always()" in lines[i - 1], f"{path}:{i + 1}: the snippet's diff step lacks if: always()")


def main():
    whirl, source = sys.argv[1], sys.argv[2]
    github(os.path.join(source, "docs", "ci", "github-actions.yml"), whirl, source)
    gitlab(os.path.join(source, "docs", "ci", "gitlab-ci.yml"), whirl, source)
    readme(os.path.join(source, "README.md"))
    # The test can fail: an option whirl lacks is caught.
    before = len(failures)
    check_whirl_call("self-test", "build/src/cli/whirl", "diff", ["--no-such-option"], whirl, source)
    if len(failures) != before + 1:
        print("the checker did not notice an unknown option")
        return 1
    del failures[before:]
    for f in failures:
        print(f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
