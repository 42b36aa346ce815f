#!/usr/bin/env python3
"""Every #include between src/ folders goes down the layer order of docs/architecture.md, never up or sideways.

    base < model < integrate < analysis < figure < render < study < pipeline < report < output < cli

A file may include its own folder and any folder before it; anything else is a layering error, printed as
file:line with the include. Also fails on a src/ folder that is not in the order (a new layer must be placed).
"""
import pathlib
import re
import sys

ORDER = ["base", "model", "integrate", "analysis", "figure", "render", "study", "pipeline", "report", "output",
         "cli"]
INCLUDE = re.compile(r'^\s*#\s*include\s+"([a-z_0-9]+)/[^"]+"')


def main(root: pathlib.Path) -> int:
    src = root / "src"
    rank = {name: i for i, name in enumerate(ORDER)}
    errors = []
    for folder in sorted(p for p in src.iterdir() if p.is_dir()):
        if folder.name not in rank:
            errors.append(f"src/{folder.name}: a folder outside the layer order {ORDER}")
            continue
        for path in sorted(folder.rglob("*.[ch]pp")):
            for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
                m = INCLUDE.match(line)
                if not m:
                    continue
                target = m.group(1)
                if target not in rank:
                    errors.append(f"{path.relative_to(root)}:{number}: includes unknown folder {target}/")
                elif target != folder.name and rank[target] >= rank[folder.name]:
                    direction = "sideways" if rank[target] == rank[folder.name] else "up"
                    errors.append(f"{path.relative_to(root)}:{number}: {folder.name} includes {target}/ ({direction})")
    for e in errors:
        print(e)
    print(f"{len(errors)} layering error(s)")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main(pathlib.Path(sys.argv[1]) if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parents[2]))
