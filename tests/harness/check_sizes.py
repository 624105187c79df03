#!/usr/bin/env python3
"""Fails when a library source file is longer than MAX_FILE lines or a
function body longer than MAX_FUNCTION lines (issue 20's size rule: a file
or function that outgrows it holds more than one concern).

usage: check_sizes.py SOURCE_ROOT [--list]

A function body is found the way the repository's clang-format writes it:
an opening brace alone on its line, at the indentation of the signature,
closed by the brace at the same indentation. Namespaces, classes, structs
and enums are not functions.
"""
import os
import re
import sys

MAX_FILE = 600
MAX_FUNCTION = 100
NOT_FUNCTIONS = re.compile(r"^\s*(namespace|class|struct|enum|union|template|extern)\b")


def functions(lines):
    """(name, first line, length) of each outermost function body."""
    result = []
    i = 0
    while i < len(lines):
        m = re.match(r"^( *)\{\s*$", lines[i])
        if not m:
            i += 1
            continue
        indent = m.group(1)
        # The signature: the lines above at the same indentation, up to a
        # blank line.
        j = i - 1
        while j >= 0 and lines[j].strip() and not lines[j].startswith(indent + "}"):
            if not lines[j].startswith(indent + " ") and lines[j].startswith(indent):
                break
            j -= 1
        head = lines[j] if j >= 0 else ""
        close = re.compile("^" + indent + r"\}")
        k = i + 1
        while k < len(lines) and not close.match(lines[k]):
            k += 1
        if NOT_FUNCTIONS.match(head) or "(" not in "".join(lines[j:i]):
            i += 1  # look inside (a namespace or a class holds functions)
            continue
        name = re.sub(r"\s+", " ", " ".join(l.strip() for l in lines[j:i]))
        result.append((name[:90], i + 1, k - i - 1))
        i = k + 1
    return result


def main(argv):
    if not argv:
        print(__doc__, file=sys.stderr)
        return 2
    root, listing = argv[0], "--list" in argv
    failures = []
    for folder in ("source", "include"):
        for base, _, files in os.walk(os.path.join(root, folder)):
            for name in sorted(files):
                if not name.endswith((".cc", ".h")):
                    continue
                path = os.path.join(base, name)
                rel = os.path.relpath(path, root)
                with open(path) as f:
                    lines = f.read().split("\n")
                if len(lines) > MAX_FILE:
                    failures.append(f"{rel}: {len(lines)} lines (at most {MAX_FILE})")
                for fname, line, length in functions(lines):
                    if length > MAX_FUNCTION or listing and length > 60:
                        message = f"{rel}:{line}: {fname}: {length} lines"
                        if length > MAX_FUNCTION:
                            failures.append(message + f" (at most {MAX_FUNCTION})")
                        else:
                            print(message)
    for f in failures:
        print(f)
    if failures:
        print(f"{len(failures)} file(s) or function(s) too long: split them "
              "where one concern ends and the next begins.")
        return 1
    print("every file and function within the size rule")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
