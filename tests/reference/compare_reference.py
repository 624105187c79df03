#!/usr/bin/env python3
"""Runs a scene and compares its summary.json and convergence.csv, without
the measured times and memory, with a stored reference.

usage: compare_reference.py [--update] PROGRAM REFERENCE_DIR WORK_DIR SCENE [--set X=Y ...]

SCENE "default" runs the built-in default scene.

The numbers are compared as the program prints them (10 significant digits
in summary.json, 8 in convergence.csv): a serial run that assembles in the
same order reproduces them exactly. --update writes the reference instead.
"""
import csv
import io
import json
import os
import shutil
import subprocess
import sys

# What a run measures rather than computes.
TIMING_KEYS = {"seconds", "peak_memory_mb", "setup_seconds", "run_seconds",
               "critical_seconds", "timing_repeats"}


def is_timing_column(name):
    return (name.startswith("seconds") or name.endswith("_seconds")
            or name in ("peak_memory_mb", "bytes_per_dof"))


def strip_json(value):
    if isinstance(value, dict):
        # The mesh file by name: the build directory differs between trees.
        return {k: (os.path.basename(v) if k == "mesh" else strip_json(v))
                for k, v in value.items() if k not in TIMING_KEYS}
    if isinstance(value, list):
        return [strip_json(v) for v in value]
    return value


def normalised_summary(path):
    with open(path) as f:
        data = json.load(f, parse_float=str, parse_int=str)
    return json.dumps(strip_json(data), indent=1, sort_keys=True) + "\n"


def normalised_csv(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        return ""
    keep = [i for i, name in enumerate(rows[0]) if not is_timing_column(name)]
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    for row in rows:
        writer.writerow([row[i] for i in keep if i < len(row)])
    return out.getvalue()


def main(argv):
    update = False
    if argv and argv[0] == "--update":
        update, argv = True, argv[1:]
    if len(argv) < 4:
        print(__doc__, file=sys.stderr)
        return 2
    program, reference, work, scene = argv[:4]
    overrides = argv[4:]
    if os.path.isdir(work):
        shutil.rmtree(work)
    os.makedirs(work)
    output = os.path.join(work, "output")
    command = [program] + ([] if scene in ("", "default") else [scene]) + [
               "--output", output,
               "--set", "Output/VTU=false"] + overrides
    run = subprocess.run(command, stdout=subprocess.PIPE,
                         stderr=subprocess.STDOUT, text=True)
    # 1: an expectation failed, which the reference records too.
    if run.returncode not in (0, 1):
        print(run.stdout)
        print("FAIL: '%s' exited with %d" % (" ".join(command), run.returncode))
        return 1
    files = {"summary.json": normalised_summary,
             "convergence.csv": normalised_csv}
    failed = False
    for name, normalise in files.items():
        text = normalise(os.path.join(output, name))
        stored = os.path.join(reference, name)
        if update:
            os.makedirs(reference, exist_ok=True)
            with open(stored, "w") as f:
                f.write(text)
            print("wrote", stored)
            continue
        with open(stored) as f:
            expected = f.read()
        if text != expected:
            import difflib
            failed = True
            print("FAIL: %s differs from %s:" % (name, stored))
            sys.stdout.writelines(difflib.unified_diff(
                expected.splitlines(True), text.splitlines(True),
                "reference", "this run", n=1))
        else:
            print("same as the reference:", name)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
