#!/usr/bin/env python3
"""Every C++ source of the project as .clang-format lays it out, checked by clang-format-14.

Walks src/, tests/ and tools/ for .cpp and .hpp files and asks clang-format-14 whether any would change
(--dry-run --Werror). Prints each file that would and how to fix it; exits 1 then (the ctest
format_check), and 2 when clang-format-14 is missing (tools/setup-deps installs it).
Usage: tools/checks/format_check.py [ROOT]
To lay the files out: clang-format-14 -i FILE...
"""
import os
import shutil
import subprocess
import sys

FOLDERS = ("src", "tests", "tools")


def sources(root):
    for folder in FOLDERS:
        for directory, subdirectories, files in os.walk(os.path.join(root, folder)):
            subdirectories.sort()
            for name in sorted(files):
                if name.endswith((".cpp", ".hpp")):
                    yield os.path.join(directory, name)


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "..")
    formatter = shutil.which("clang-format-14")
    if formatter is None:
        print("format check: clang-format-14 is not installed (tools/setup-deps installs it)")
        return 2
    files = list(sources(root))
    unformatted = []
    for start in range(0, len(files), 100):
        batch = files[start:start + 100]
        run = subprocess.run([formatter, "--dry-run", "--Werror", "--style=file"] + batch, capture_output=True, text=True)
        if run.returncode != 0:
            unformatted += sorted({line.split(":")[0] for line in run.stderr.splitlines() if ": error:" in line})
    for f in unformatted:
        print(f"{os.path.relpath(f, root)}: not as .clang-format lays it out (clang-format-14 -i {os.path.relpath(f, root)})")
    print(f"format check: {len(files)} files, {len(unformatted)} not formatted")
    return 1 if unformatted else 0


if __name__ == "__main__":
    sys.exit(main())
