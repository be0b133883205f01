"""ARCHITECTURE.md names every file of the engine under its folder's heading, so that
the page a newcomer reads first cannot fall behind the tree.

A file counts as named when its file name (Foo.h, Foo.cxx) or its stem written with
both extensions (`Foo.{h,cxx}`) appears in the section of its folder: the `### folder/`
heading (or `### root` for the entry headers) up to the next heading.

usage: CheckArchitecturePage.py SOURCE_DIR
"""
import os
import re
import sys


def sections(text):
    """Heading word ('root', 'solve/', ...) -> the text under it."""
    out = {}
    parts = re.split(r"^### +", text, flags=re.M)
    for part in parts[1:]:
        heading, _, body = part.partition("\n")
        key = heading.split()[0].rstrip(":")
        out[key] = body.split("\n## ")[0]
    return out


def named(body, name):
    stem, ext = os.path.splitext(name)
    if re.search(r"(?<![A-Za-z0-9_])" + re.escape(name) + r"(?![A-Za-z0-9_])", body):
        return True
    group = re.search(r"(?<![A-Za-z0-9_])" + re.escape(stem) + r"\.\{([a-z,]+)\}", body)
    return bool(group and ext[1:] in group.group(1).split(","))


def main():
    source = sys.argv[1]
    engine = os.path.join(source, "Filters", "Engine")
    with open(os.path.join(source, "ARCHITECTURE.md"), encoding="utf-8") as f:
        pages = sections(f.read())
    missing = []
    for dirpath, _, files in os.walk(engine):
        relative = os.path.relpath(dirpath, engine).replace(os.sep, "/")
        key = "root" if relative == "." else relative + "/"
        for name in sorted(files):
            if not name.endswith((".h", ".cxx")):
                continue
            body = pages.get(key, "")
            if not named(body, name):
                missing.append(f"{key}{'' if key.endswith('/') else ': '}{name}")
    for m in missing:
        print(f"ARCHITECTURE.md does not name {m} under its folder's heading")
    if missing:
        return 1
    print("ARCHITECTURE.md names every engine file under its folder")
    return 0


if __name__ == "__main__":
    sys.exit(main())
