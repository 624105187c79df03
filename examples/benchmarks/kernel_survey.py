#!/usr/bin/env python3
"""The particles' kernel against accuracy and solver iterations.

Runs each scene once per kernel (``--set "Method/Kernel=K"``, VTU off) and
writes, per scene, method and kernel, the finest level's DoFs, L2, H1 and
Dirichlet-boundary errors, the solver and its iterations, each error over
that of the first kernel, and whether the scene's expectations held (or,
for a run that stopped with an error, its message). Scenes without a
meshfree method (which refuse Method/Kernel) are skipped.

usage: kernel_survey.py MESHBLEND OUT.csv "KERNEL;KERNEL..." SCENE... [-- OPTION...]
  e.g. kernel_survey.py build/meshblend kernel_survey.csv \
         "cubic spline;wendland c2" examples/scenes/*.prm -- --set Mesh/Refinements=3
Options after "--" go to every run.
"""
import csv
import json
import os
import shutil
import subprocess
import sys
import tempfile


def finest_levels(summary):
    """(method label, finest level) of every method in a summary.json."""
    for method in summary["methods"]:
        if method["levels"]:
            yield method["method"], method["levels"][-1]


def run(meshblend, scene, kernel, options, work):
    out = os.path.join(work, "run")
    shutil.rmtree(out, ignore_errors=True)  # no earlier run's summary
    result = subprocess.run(
        [meshblend, scene, "--quiet", "--output", out,
         "--set", "Method/Kernel=" + kernel, "--set", "Output/VTU=false"]
        + options,
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    # 0: expectations held, 1: one failed; anything else (2: an error, a
    # signal) leaves no result of this run.
    if result.returncode not in (0, 1):
        return None, result.stdout
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f), result.stdout


def main(argv):
    if len(argv) < 5:
        sys.exit(__doc__)
    meshblend, table, kernels = argv[1], argv[2], argv[3].split(";")
    rest = argv[4:]
    scenes = rest[:rest.index("--")] if "--" in rest else rest
    options = rest[rest.index("--") + 1:] if "--" in rest else []
    if not scenes:
        sys.exit(__doc__)
    rows = []
    with tempfile.TemporaryDirectory() as work:
        for scene in scenes:
            first = {}
            for kernel in kernels:
                summary, log = run(meshblend, scene, kernel, options, work)
                if summary is None:
                    if "Method/Kernel" in log and kernel == kernels[0]:
                        print(f"{scene}: no meshfree method, skipped",
                              file=sys.stderr)
                        break
                    # A refusal (a singular moment matrix, a diverging
                    # solver) is a result of the survey too.
                    message = next((line for line in log.splitlines()
                                    if "error:" in line), log.strip())
                    rows.append([os.path.basename(scene), "", kernel] +
                                [""] * 8 + [message])
                    continue
                for label, level in finest_levels(summary):
                    errors = level["errors"]
                    solver = level.get("solver") or {}
                    # Ratios only against the first kernel's own run.
                    if kernel == kernels[0]:
                        first[label] = errors
                    base = first.get(label, {})
                    ratio = {
                        norm: (errors[norm] / base[norm]
                               if base.get(norm) and errors.get(norm) is not None
                               else float("nan"))
                        for norm in ("L2", "H1")
                    }
                    rows.append([
                        os.path.basename(scene), label, kernel,
                        level["dofs"]["total"], errors["L2"], errors["H1"],
                        errors.get("dirichlet_boundary_max"),
                        solver.get("name"), solver.get("iterations"),
                        f"{ratio['L2']:.3g}", f"{ratio['H1']:.3g}",
                        str(summary["passed"]).lower()
                    ])
                print(f"{scene}: {kernel} done", file=sys.stderr)
    with open(table, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow([
            "scene", "method", "kernel", "dofs", "L2", "H1",
            "dirichlet_boundary_max", "solver", "iterations",
            "L2_over_first_kernel", "H1_over_first_kernel",
            "expectations_passed_or_error"
        ])
        writer.writerows(rows)


if __name__ == "__main__":
    main(sys.argv)
