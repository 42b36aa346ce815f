#!/usr/bin/env bash
# The C++ tree is laid out by the checked-in .clang-format: this fails on any file that clang-format would
# change, and names it. Usage: format_test.sh SOURCE_DIR. Skipped (77) without clang-format 14, the
# version the tree was formatted with (other versions lay out some constructs differently).
set -euo pipefail
cd "$1"
command -v clang-format >/dev/null || { echo "skipped: no clang-format"; exit 77; }
version=$(clang-format --version | grep -oE '[0-9]+\.[0-9]+\.[0-9]+' | head -1)
[[ ${version%%.*} == 14 ]] || { echo "skipped: clang-format $version, the tree is laid out by 14"; exit 77; }
mapfile -t files < <(find src tests -name '*.cpp' -o -name '*.hpp' | sort)
bad=()
for f in "${files[@]}"; do
  clang-format --dry-run --Werror "$f" >/dev/null 2>&1 || bad+=("$f")
done
if [[ ${#bad[@]} -gt 0 ]]; then
  echo "not laid out by .clang-format (run: clang-format -i FILE): ${bad[*]}"
  exit 1
fi
echo "${#files[@]} files laid out by .clang-format"
