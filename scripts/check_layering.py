#!/usr/bin/python3
"""Check the one-way house of DESIGN.md §1/§6 on every #include in src/ and include/raceway/.

Layers, lowest first (a layer may include its own and lower ones only):
  core < geometry, io < contact, kinematics < signal, bearing, surface < model, statics
  < solver < config < run, analysis, sweep < app
and two rules of their own: toml++ is included only under config/ (text meets the model there),
and nothing outside src/app includes an app header. Exit 1 with one line per violation.

    /usr/bin/python3 scripts/check_layering.py [ROOT]
"""
import pathlib
import re
import sys

RANK = {
    "core": 0,
    "geometry": 1, "io": 1,
    "contact": 2, "kinematics": 2,
    "signal": 3, "bearing": 3, "surface": 3,
    "model": 4, "statics": 4,
    "solver": 5,
    "config": 6,
    "run": 7, "analysis": 7, "sweep": 7,
    "app": 8,
}
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^">]+)[">]')


def layer_of(path, root):
    parts = path.relative_to(root).parts
    if parts[0] == "src" and len(parts) > 2:
        return parts[1]
    if parts[:2] == ("include", "raceway") and len(parts) > 3:
        return parts[2]
    return None


def main():
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).parent.parent)
    problems = []
    files = [p for d in ("src", "include") for p in (root / d).rglob("*")
             if p.suffix in (".hpp", ".cpp", ".h", ".in")]
    for path in sorted(files):
        layer = layer_of(path, root)
        if layer is None:
            continue
        if layer not in RANK:
            problems.append(f"{path.relative_to(root)}: layer '{layer}' is not in the house")
            continue
        for number, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
            m = INCLUDE.match(line)
            if not m:
                continue
            target = m.group(1)
            where = f"{path.relative_to(root)}:{number}"
            if target.startswith("toml++") and layer != "config":
                problems.append(f"{where}: includes {target}; only config/ may include toml++")
            if target.startswith("raceway/"):
                used = target.split("/")[1]
                if used not in RANK:
                    problems.append(f"{where}: includes {target} of unknown layer '{used}'")
                elif RANK[used] > RANK[layer]:
                    problems.append(f"{where}: {layer}/ includes {target}, a higher layer")
            elif layer != "app" and ("app/" in target or target in ("cli_support.hpp",
                                                                      "commands.hpp")):
                problems.append(f"{where}: {layer}/ includes the app header {target}")
    for p in problems:
        print(p)
    print(f"layering: {len(files)} files, {len(problems)} violation(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
