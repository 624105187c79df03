#!/usr/bin/env python3
"""Runs verification and stability cases over several particle layouts.

A case whose particles are perturbed at random passes or fails for the one
layout its seed draws. This script runs named cases of
tests/verification/cases.txt and examples/scenes/stability/cases.txt again
with Particles/Seed = 1..N (and the draw chosen), and writes one CSV row per
case, seed and method: whether the scene's own expectations held, and the
fitted rates. It measures how much a claim depends on the layout; the
ctests keep the layout of their seed.

  examples/stability/seed_sweep.py --cases NAME[,NAME...] [--seeds N]
      [--draws sequence|position] [--csv FILE] [--program build/meshblend]
"""
import argparse
import csv
import json
import os
import shlex
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENES = os.path.join(ROOT, 'examples', 'scenes')


def verification_cases():
    cases = {}
    for line in open(os.path.join(ROOT, 'tests', 'verification', 'cases.txt')):
        if line.startswith('#') or '|' not in line:
            continue
        name, scene, _, *args = [f.strip() for f in line.split(' | ')]
        here = os.path.join(ROOT, 'tests', 'verification')
        words = shlex.split(args[0]) if args else []
        words = [w.replace('@scenes@', SCENES).replace(
            '@data@', os.path.join(ROOT, 'tests', 'data')).replace('@here@', here)
            for w in words]
        path = scene.replace('@here@', here)
        cases[name] = (path if os.path.isabs(path) else os.path.join(SCENES, path), words)
    return cases


def stability_cases():
    cases = {}
    for line in open(os.path.join(SCENES, 'stability', 'cases.txt')):
        if line.startswith('#') or '|' not in line:
            continue
        name, scene, overrides, expected = [f.strip() for f in line.split('|')]
        words = []
        for o in overrides.split(';'):
            if o.strip():
                words += ['--set', o.strip()]
        cases['stability.' + name] = (os.path.join(SCENES, 'stability', scene), words)
    return cases


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--cases', required=True,
                        help='comma-separated: verification names (scene.*) '
                        'or stability.<row>')
    parser.add_argument('--seeds', type=int, default=5)
    parser.add_argument('--draws', choices=['sequence', 'position'], default='sequence')
    parser.add_argument('--csv', default='output/seed_sweep/seed_sweep.csv')
    parser.add_argument('--program', default=os.path.join(ROOT, 'build', 'meshblend'))
    options = parser.parse_args()
    known = verification_cases()
    known.update(stability_cases())
    names = [n.strip() for n in options.cases.split(',') if n.strip()]
    unknown = [n for n in names if n not in known]
    if unknown:
        sys.exit('seed_sweep: unknown case(s) %s; name a line of '
                 'tests/verification/cases.txt or stability.<row>' % ', '.join(unknown))
    os.makedirs(os.path.dirname(os.path.abspath(options.csv)), exist_ok=True)
    rows = []
    for name in names:
        scene, words = known[name]
        for seed in range(1, options.seeds + 1):
            out = os.path.join(os.path.dirname(os.path.abspath(options.csv)),
                               '%s_%s_%d' % (name, options.draws, seed))
            summary = os.path.join(out, 'summary.json')
            if os.path.exists(summary):
                os.remove(summary)
            command = [options.program, scene, '--quiet', *words,
                       '--set', 'Particles/Seed=%d' % seed,
                       '--set', 'Particles/Perturbation draws=' + options.draws,
                       '--output', out]
            run = subprocess.run(command, stdout=subprocess.PIPE,
                                 stderr=subprocess.STDOUT, text=True)
            if not os.path.exists(summary):
                last = run.stdout.strip().splitlines()[-1:] or ['']
                rows.append({'case': name, 'draws': options.draws, 'seed': seed,
                             'method': '', 'passed': 'error', 'rate_l2': '',
                             'rate_h1': '', 'note': last[0][:160]})
                print('%-50s seed %d: stopped: %s' % (name, seed, rows[-1]['note']))
                continue
            data = json.load(open(summary))
            failed = [e.get('text', e.get('check', '')) for e in data.get('expectations', [])
                      if not e.get('passed', True)]
            for method in data['methods']:
                rates = method.get('rates', {})
                rows.append({'case': name, 'draws': options.draws, 'seed': seed,
                             'method': method['method'],
                             'passed': 'yes' if data.get('passed') else 'no',
                             'rate_l2': rates.get('L2'), 'rate_h1': rates.get('H1'),
                             'note': '; '.join(str(f) for f in failed)[:160]})
            print('%-50s seed %d: %s' % (name, seed, 'pass' if data.get('passed') else 'FAIL'))
    with open(options.csv, 'w', newline='') as f:
        writer = csv.DictWriter(f, fieldnames=['case', 'draws', 'seed', 'method', 'passed',
                                               'rate_l2', 'rate_h1', 'note'])
        writer.writeheader()
        writer.writerows(rows)
    print('wrote', options.csv)


if __name__ == '__main__':
    main()
