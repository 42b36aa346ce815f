#!/usr/bin/env bash
# No tracked file outside tests/ points at material a user's clone does not have: the team's shared folder
# (../shared, shared/paper, shared/reference) or its design brief ("DESIGN §…", DESIGN.md). The repository
# documents itself in docs/; the paper is cited by its title.
# Usage: references_test.sh SOURCE_DIR. Exits 77 (skipped) when SOURCE_DIR is not a git checkout.
set -uo pipefail
source_dir=$1
if ! git -C "$source_dir" rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  echo "skipped: $source_dir is not a git checkout"
  exit 77
fi
cd "$source_dir" || exit 1
hits=$(git ls-files -z -- . ':!:tests/' | xargs -0 grep -n -I -F \
         -e '../shared' -e 'shared/paper' -e 'shared/reference' -e 'DESIGN §' -e 'DESIGN.md' -- 2>/dev/null)
if [[ -n "$hits" ]]; then
  echo "These lines refer to files outside the repository; point them into docs/ instead:"
  echo "$hits"
  exit 1
fi
echo "no references outside the repository in $(git ls-files -- . ':!:tests/' | wc -l) tracked files"
