#!/usr/bin/env python3
"""scripts/mutate --list finds the mutants a fixture's lines call for, leaves the fixture as it was, samples
deterministically, maps a src/ file to its folder's test binary, takes FILE:LINE, and leaves a running
mutant's backup alone (--list, and a second run on the same build tree). Usage: mutate_test.py SOURCE_DIR."""
import fcntl, hashlib, pathlib, re, subprocess, sys, tempfile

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

# FILE:LINE lists that line's mutants only.
line = [x for x in listing("--count", "1000", f"{fixture}:9") if re.match(r"tests/docs/mutate_fixture\.cpp:\d", x)]
if not line or any(not x.startswith("tests/docs/mutate_fixture.cpp:9: ") for x in line) or len(line) != len(found[9]):
    failures.append(f"{fixture.name}:9 listed {line}, not line 9's {len(found[9])} mutants")

# The suite runs this test while scripts/mutate holds a mutant in place with its backup in DIR/mutate-backup:
# --list must not take that backup for a killed run's (it once restored the file mid-check), and a second run on
# the same build tree is refused while the first holds DIR/mutate.lock.
with tempfile.TemporaryDirectory() as tmp:
    saved = pathlib.Path(tmp) / "mutate-backup" / "tests" / "docs" / "mutate_fixture.cpp"
    saved.parent.mkdir(parents=True)
    saved.write_bytes(fixture.read_bytes())
    listing("--build", tmp, "--count", "0", str(fixture))
    if not saved.exists():
        failures.append("--list restored (and removed) a backup in its build tree")
    with open(pathlib.Path(tmp) / "mutate.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        out = subprocess.run([sys.executable, str(script), "--build", tmp, str(fixture)], cwd=root,
                             capture_output=True, text=True, timeout=60)
    if out.returncode == 0 or "another run holds" not in out.stderr or not saved.exists():
        failures.append(f"a run on a locked build tree was not refused ({out.returncode}: {out.stderr.strip()})")

if failures:
    print("\n".join(failures))
    sys.exit(1)
print(f"scripts/mutate --list: {sum(len(v) for v in found.values())} mutants on {len(found)} fixture lines as expected")
