# whirl's CI as a GitLab CI pipeline: copy it to .gitlab-ci.yml.
# Builds and tests on Debian 12, renders the CI-sized study checked against the paper's claims
# (`--check`: exit 3 on a failure reports/quick.toml does not list in [[paper.expected_failures]], or on an
# expected failure that passed), diffs it against the committed reference tests/golden/quick/ whatever
# --check returned (exit 4 on any changed verdict), keeps the report as an artifact, publishes junit.xml
# as the pipeline's test report and prints both Markdown digests in the job log (GitLab has no job summary
# page). README.md, "Use in CI", explains the gates; .ci/run runs the same steps locally.
whirl:
  image: debian:12
  script:
    - scripts/test
    - check=0
    - build/src/cli/whirl report reports/quick.toml --out reports/quick --check || check=$?
    - diff=0
    - build/src/cli/whirl diff tests/golden/quick reports/quick --out reports/quick-diff > /dev/null || diff=$?
    - cat reports/quick/summary.md reports/quick-diff/diff.md
    - echo "whirl report --check exited $check, whirl diff exited $diff"
    - test "$check" -eq 0 && test "$diff" -eq 0
  artifacts:
    when: always
    paths:
      - reports/quick/
      - reports/quick-diff/
    reports:
      junit: reports/quick/junit.xml
