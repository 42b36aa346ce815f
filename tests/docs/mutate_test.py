#!/usr/bin/env python3
"""scripts/mutate --list finds the mutants a fixture's lines call for, leaves the fixture as it was, samples
deterministically, and maps a src/ file to its folder's test binary. Usage: mutate_test.py SOURCE_DIR."""
import hashlib, pathlib, re, subprocess, sys

root = pathlib.Path(sys.argv[1]).resolve()
script = root / "scripts" / "mutate"
fixture = root / "tests" / "docs" / "mutate_fixture.cpp"
KINDS = {"relational": "relational ", "bound": "bound ", "negate": "negate ", "swap": "swap ",
         "constant": "constant ", "drop": "drop ", "return": "return default"}
failures = []


def listing(*args):
    out = subprocess.run([sys.executable, str(script), "--list", *args], cwd=root, capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"scripts/mutate --list {' '.join(args)} exited {out.returncode}: {out.stderr}")
    return out.stdout.splitlines()


def mutants(lines):
    """{line number: [operator descriptions]} of the fixture's mutant lines."""
    found = {}
    for line in lines:
        m = re.match(r"tests/docs/mutate_fixture\.cpp:(\d+): (.*)", line)
        if m:
            found.setdefault(int(m.group(1)), []).append(m.group(2))
    return found


before = hashlib.sha1(fixture.read_bytes()).hexdigest()
full = listing("--count", "1000", str(fixture))
found = mutants(full)
for n, text in enumerate(fixture.read_text().splitlines(), 1):
    m = re.search(r"expect: ([\w ]+)", text)
    if not m:
        continue
    expected = m.group(1).split()
    ops = found.get(n, [])
    if expected == ["none"]:
        if ops:
            failures.append(f"line {n}: expected no mutant, got {ops}")
        continue
    for kind in expected:
        if not any(op.startswith(KINDS[kind]) for op in ops):
            failures.append(f"line {n}: no '{kind}' mutant among {ops}")
    unexpected = [op for op in ops if not any(op.startswith(KINDS[k]) for k in expected)]
    if unexpected:
        failures.append(f"line {n}: mutants not in its expect list: {unexpected}")
marked = {n for n, text in enumerate(fixture.read_text().splitlines(), 1) if "expect:" in text}
if set(found) - marked:
    failures.append(f"mutants on lines without an expect comment: {sorted(set(found) - marked)}")
if hashlib.sha1(fixture.read_bytes()).hexdigest() != before:
    failures.append("the fixture changed under --list")

# The sample: the same twice, a subset of the full list, and as many as asked for.
small = listing("--count", "5", str(fixture))
if small != listing("--count", "5", str(fixture)):
    failures.append("two --count 5 listings differ")
picked = [line for line in small if re.match(r"tests/docs/mutate_fixture\.cpp:\d+: ", line)]
if len(picked) != 5 or not set(picked) <= set(full):
    failures.append(f"--count 5 gave {len(picked)} mutants, not 5 of the full list: {picked}")
if not any(line.endswith(f"{sum(len(v) for v in found.values())} mutants of 1 file(s)") for line in full):
    failures.append(f"the full listing's count line is wrong: {full[-1]}")

# A src/ file is tested by its folder's binary that holds <file>_test.cpp.
mapping = listing("--count", "0", "src/report/comparison.cpp", "src/output/report_diff.cpp")
for expected in ("src/report/comparison.cpp: tests report_tests", "src/output/report_diff.cpp: tests output_tests"):
    if expected not in mapping:
        failures.append(f"missing '{expected}' in {mapping}")

if failures:
    print("\n".join(failures))
    sys.exit(1)
print(f"scripts/mutate --list: {sum(len(v) for v in found.values())} mutants on {len(found)} fixture lines as expected")
