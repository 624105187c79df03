#!/usr/bin/env python3
"""Runs meshblend on mutated scenes: every run must end either with a result
(exit 0, or 1 for a failed expectation, and a summary.json that parses) or
with the program's own error message (exit 2, "meshblend: error: ..."),
never by a signal, an uncaught exception, an abort or a hang.

usage: fuzz_scenes.py PROGRAM WORK_DIR SEED CASES SCENE [SCENE ...]
       fuzz_scenes.py PROGRAM WORK_DIR SEED --iterations N SCENE [SCENE ...]

Each case takes one of the SCENEs and applies one to three mutations, drawn
with a fixed SEED so that a failure can be replayed: a value replaced by a
hostile one (nan, inf, a huge or negative number, text, an unbalanced
expression, an empty or a very long value, or a valid but extreme number),
a line deleted or repeated, a section renamed, a line of garbage
inserted, or a damaged copy of the mesh or particle file the scene names
(fuzz_files.py: truncated, shuffled, a line deleted or repeated, bytes
corrupted, emptied). A run that exits 0 or 1 must also leave complete
results: a summary.json that parses, with finite errors wherever the scene
has an exact solution, and CSV files whose rows all have the header's
number of fields (no partial file in place of a complete one). A failing
case is written to WORK_DIR/failed_NNN.prm with the program's output
beside it.
"""

import json
import os
import random
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fuzz_files  # noqa: E402

HOSTILE_VALUES = ["nan", "inf", "-inf", "-1", "0", "1e308", "-1e308", "",
                  "abc", "((", "1,,2", "1; 2;", "x*", "1e-320", "3.5.5",
                  "0x10", "999999999999", "sqrt(-1)", "1/0", "a" * 5000,
                  # valid but extreme: runs that must end in a result or a
                  # clear refusal
                  "1e-12", "1e12", "0.5", "2", "3", "100", "1e-3"]
GARBAGE_LINES = ["set", "end", "subsection", "set = 1", "subsection Nowhere",
                 "set Unknown entry = 1", "\t\t", "=", "subsection Method"]
TIMEOUT_SECONDS = 60


def mutate(lines, rng):
    """One random mutation of the scene's lines (a new list)."""
    lines = list(lines)
    settable = [i for i, l in enumerate(lines) if l.strip().startswith("set ")
                and "=" in l]
    kind = rng.choice(["value", "value", "value", "delete", "repeat",
                       "rename", "garbage"])
    if kind == "value" and settable:
        i = rng.choice(settable)
        head = lines[i].split("=", 1)[0]
        lines[i] = head + "= " + rng.choice(HOSTILE_VALUES)
    elif kind == "delete" and lines:
        del lines[rng.randrange(len(lines))]
    elif kind == "repeat" and lines:
        i = rng.randrange(len(lines))
        lines.insert(i, lines[i])
    elif kind == "rename":
        sections = [i for i, l in enumerate(lines)
                    if l.strip().startswith("subsection ")]
        if sections:
            i = rng.choice(sections)
            lines[i] = "subsection " + rng.choice(["Nowhere", "", "Method x"])
    else:
        lines.insert(rng.randrange(len(lines) + 1), rng.choice(GARBAGE_LINES))
    return lines


def check_results(output_dir, lines):
    """None if the results of a run that ended normally are complete and
    finite, else what was wrong."""
    summary = os.path.join(output_dir, "summary.json")
    try:
        with open(summary) as f:
            data = json.load(f)
    except (OSError, ValueError) as e:
        return "summary.json is unreadable: %s" % e
    has_exact = any(l.strip().startswith(("set Exact solution",
                                          "set Exact displacement"))
                    and l.split("=", 1)[-1].strip() for l in lines)
    if has_exact:
        for method in data.get("methods", []):
            for level in method.get("levels", []):
                errors = level.get("errors", {})
                for key in ("L2", "H1"):
                    if key in errors and errors[key] is None:
                        return "%s %s error of level %s is not finite" % (
                            method.get("method"), key, level.get("level"))
    for name in sorted(os.listdir(output_dir)):
        if not name.endswith(".csv"):
            continue
        with open(os.path.join(output_dir, name), errors="replace") as f:
            rows = [r for r in f.read().splitlines() if r]
        if rows and any(r.count(",") != rows[0].count(",") for r in rows):
            return "%s has rows of different lengths (a partial file?)" % name
    return None


def check(run, output_dir, lines):
    """None if the run ended as it should, else what was wrong."""
    text = run.stdout + run.stderr
    if run.returncode < 0 or run.returncode >= 128:
        return "ended by a signal (exit %d)" % run.returncode
    if "exception is currently uncaught" in text or "terminate called" in text:
        return "an exception escaped"
    if run.returncode == 2:
        marker = "meshblend: error: "
        at = run.stderr.find(marker)
        if at < 0 or not run.stderr[at + len(marker):].strip():
            return "exit 2 without the program's error message"
        return None
    if run.returncode not in (0, 1):
        return "unexpected exit %d" % run.returncode
    problem = check_results(output_dir, lines)
    return "exit %d but %s" % (run.returncode, problem) if problem else None


def main(argv):
    if len(argv) < 5:
        print(__doc__, file=sys.stderr)
        return 2
    program, work, seed = argv[0], os.path.abspath(argv[1]), int(argv[2])
    if argv[3] == "--iterations":
        cases, scenes = int(argv[4]), argv[5:]
    else:
        cases, scenes = int(argv[3]), argv[4:]
    os.makedirs(work, exist_ok=True)
    rng = random.Random(seed)
    mesh_dir = os.path.join(os.path.dirname(os.path.abspath(program)),
                            "meshes")
    bases = []
    for path in scenes:
        with open(path) as f:
            lines = fuzz_files.absolute_references(
                f.read().splitlines(), os.path.dirname(os.path.abspath(path)),
                mesh_dir)
        bases.append((path, lines))
    failures = 0
    counts = {}
    for case in range(cases):
        path, lines = rng.choice(bases)
        for _ in range(rng.randint(1, 3)):
            if rng.random() < 0.2:
                lines = fuzz_files.mutate_file(lines, work, case, rng)
            else:
                lines = mutate(lines, rng)
        scene = os.path.join(work, "case_%03d.prm" % case)
        with open(scene, "w") as f:
            f.write("\n".join(lines) + "\n")
        output_dir = os.path.join(work, "output_%03d" % case)
        # Meshes resolve through the build's mesh directory.
        command = [program, scene, "--quiet", "--output", output_dir,
                   "--set", "Output/VTU=false"]
        try:
            run = subprocess.run(command, capture_output=True, text=True,
                                 timeout=TIMEOUT_SECONDS, errors="replace")
            problem = check(run, output_dir, lines)
            counts[run.returncode] = counts.get(run.returncode, 0) + 1
        except subprocess.TimeoutExpired:
            run, problem = None, "no end within %d s" % TIMEOUT_SECONDS
        if problem:
            failures += 1
            failed = os.path.join(work, "failed_%03d.prm" % case)
            os.replace(scene, failed)
            with open(failed + ".out", "w") as f:
                if run:
                    f.write(run.stdout + run.stderr)
            print("FAIL case %d (from %s): %s; scene in %s" %
                  (case, os.path.basename(path), problem, failed))
    print("%d cases from seed %d, exits %s, %d failed" %
          (cases, seed, dict(sorted(counts.items())), failures))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
