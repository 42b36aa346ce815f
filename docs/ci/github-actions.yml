# whirl's CI as a GitHub Actions workflow: copy it to .github/workflows/whirl.yml.
# Builds and tests on Debian 12, renders the CI-sized study checked against the paper's claims
# (`--check`: exit 3 on a failure reports/quick.toml does not list in [[paper.expected_failures]], or on an
# expected failure that passed), diffs it against the committed reference tests/golden/quick/ whatever
# --check returned (exit 4 on any changed verdict), uploads the report and writes both Markdown digests to
# the job summary. README.md, "Use in CI", explains the gates; .ci/run runs the same steps locally.
name: whirl

on:
  push:
  pull_request:

jobs:
  report:
    runs-on: ubuntu-latest
    container: debian:12
    steps:
      - uses: actions/checkout@v4

      - name: Build and run the tests
        run: scripts/test

      - name: Render the quick study, checked against the paper's claims
        run: build/src/cli/whirl report reports/quick.toml --out reports/quick --check

      - name: Diff against the committed reference
        if: always()
        run: build/src/cli/whirl diff tests/golden/quick reports/quick --out reports/quick-diff

      - name: Write the job summary
        if: always()
        run: cat reports/quick/summary.md reports/quick-diff/diff.md >> "$GITHUB_STEP_SUMMARY"

      - name: Upload the report
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: quick-report
          path: |
            reports/quick/
            reports/quick-diff/
