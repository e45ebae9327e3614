#!/usr/bin/env python3
"""File-size check (CTest `file_sizes`): the brief's "small files with one purpose (no source file above 700
lines)" on every .cpp/.hpp under the given folders. Usage: check_file_sizes.py LIMIT DIR...
Exit 0 clean, 1 with one line per file above LIMIT lines."""
import pathlib
import sys


def main():
    limit = int(sys.argv[1])
    bad = []
    for root in sys.argv[2:]:
        for f in sorted(pathlib.Path(root).rglob("*.[ch]pp")):
            n = len(f.read_text(errors="replace").splitlines())
            if n > limit:
                bad.append(f"{f}: {n} lines (at most {limit}: split it by purpose)")
    for b in bad:
        print(b)
    print(f"file_sizes: {len(bad)} files above {limit} lines")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
