"""The engine's folders are its layers (ARCHITECTURE.md): every quoted include in
Filters/Engine is a path from Filters/Engine to a file that exists, and a folder includes
only from its own folder or from a lower floor. Siblings on one floor (kernels/, shaft/,
output/, occupancy/) do not include each other. The VTK layer (Filters/VTK) includes the
engine only through the entry headers at the engine's root.

usage: CheckEngineLayout.py SOURCE_DIR
"""
import os
import re
import sys

# Lower numbers are lower floors. The root's entry headers sit on top.
FLOORS = {
    "base": 0,
    "scene": 1,
    "kernels": 2,
    "shaft": 2,
    "output": 2,
    "occupancy": 2,
    "visibility": 3,
    "transport": 4,
    "solve": 5,
    "": 6,
}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def folder_of(relative):
    parts = relative.split("/")
    return parts[0] if len(parts) > 1 else ""


def engine_problems(engine):
    problems = []
    for dirpath, _, files in os.walk(engine):
        for name in files:
            if not name.endswith((".h", ".cxx")):
                continue
            path = os.path.join(dirpath, name)
            relative = os.path.relpath(path, engine).replace(os.sep, "/")
            own = folder_of(relative)
            if own not in FLOORS:
                problems.append(f"{relative}: folder '{own}' has no floor in this check")
                continue
            with open(path, encoding="utf-8") as f:
                text = f.read()
            for target in INCLUDE.findall(text):
                if not os.path.isfile(os.path.join(engine, target)):
                    problems.append(f"{relative}: includes \"{target}\", not a path from Filters/Engine")
                    continue
                theirs = folder_of(target)
                if theirs == own:
                    continue
                if theirs not in FLOORS or FLOORS[theirs] >= FLOORS[own]:
                    problems.append(
                        f"{relative} (floor {FLOORS[own]}) includes {target} "
                        f"(floor {FLOORS.get(theirs, '?')}): upward or sideways")
    return problems


def vtk_problems(source, engine):
    entries = {n for n in os.listdir(engine) if n.endswith(".h")}
    problems = []
    vtk = os.path.join(source, "Filters", "VTK")
    for name in sorted(os.listdir(vtk)):
        if not name.endswith((".h", ".cxx")):
            continue
        with open(os.path.join(vtk, name), encoding="utf-8") as f:
            text = f.read()
        for target in INCLUDE.findall(text):
            local = os.path.isfile(os.path.join(vtk, target))
            if local or target.startswith("vtk") or target.endswith("Module.h"):
                continue
            if target not in entries:
                problems.append(f"Filters/VTK/{name}: includes \"{target}\", not an engine entry header")
    return problems


def main():
    source = sys.argv[1]
    engine = os.path.join(source, "Filters", "Engine")
    problems = engine_problems(engine) + vtk_problems(source, engine)
    for p in problems:
        print(p)
    if problems:
        print(f"{len(problems)} include(s) break the layering")
        return 1
    print("every engine include goes down a floor; Filters/VTK includes entry headers only")
    return 0


if __name__ == "__main__":
    sys.exit(main())
