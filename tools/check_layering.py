#!/usr/bin/env python3
"""Layering check (CTest `layering`): every #include "stage/..." in src/<stage>/ must name the stage itself
or one of the stages it may use, as listed by src/CMakeLists.txt (written to build/layers.txt at configure
time, one "stage:dep1,dep2" per line; the allowed set is the transitive closure). cli/ may use every stage.
Usage: check_layering.py SRC_DIR LAYERS_FILE. Exit 0 clean, 1 with one line per forbidden include."""
import pathlib
import re
import sys


def main():
    src = pathlib.Path(sys.argv[1])
    direct = {}
    for line in pathlib.Path(sys.argv[2]).read_text().splitlines():
        if ":" in line:
            name, deps = line.split(":", 1)
            direct[name] = [d for d in deps.split(",") if d]

    def closure(stage, seen=None):
        seen = set() if seen is None else seen
        for d in direct.get(stage, []):
            if d not in seen:
                seen.add(d)
                closure(d, seen)
        return seen

    include = re.compile(r'^\s*#\s*include\s+"([a-z_]+)/')
    bad = []
    for folder in sorted(p for p in src.iterdir() if p.is_dir()):
        stage = folder.name
        if stage == "cli":
            continue
        if stage not in direct:
            bad.append(f"{folder}: a folder of src/ that src/CMakeLists.txt does not declare as a stage")
            continue
        allowed = closure(stage) | {stage}
        for f in sorted(folder.glob("*.[ch]pp")):
            for n, line in enumerate(f.read_text().splitlines(), 1):
                m = include.match(line)
                if m and m.group(1) not in allowed:
                    bad.append(f"{f}:{n}: stage '{stage}' includes '{m.group(1)}/', which it may not use "
                               f"(allowed: {', '.join(sorted(allowed - {stage})) or 'none'})")
    for b in bad:
        print(b)
    print(f"layering: {len(bad)} forbidden includes")
    layers = pathlib.Path(sys.argv[2])
    cmake_lists = src / "CMakeLists.txt"
    if bad and cmake_lists.exists() and layers.stat().st_mtime < cmake_lists.stat().st_mtime:
        # The stage list is copied at configure time: a build folder configured before a stage was added
        # checks against the old list.
        print(f"layering: {layers} is older than {cmake_lists}: re-run cmake on this build folder "
              f"(cmake -S . -B {layers.parent}) and check again")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
