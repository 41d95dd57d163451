#!/usr/bin/python3
"""Ureter benchmark: thesis Table 4.1's mesh study (configs/ch4_mesh.yaml) and, with --passage, one
passage of the time-window contraction along the whole ureter (configs/ch5_time_window.yaml).

usage: ureter_bench.py --build BUILD [--out DIR] [--reps N] [--threads 1,2] [--passage]

Mesh study: for mesh5 .. mesh1 the whole default ureter runs ch4_mesh.yaml (1 ms, 2 kPa outer
pressure) on each thread count, `reps` times interleaved; medians of
  - time per step: wall time of the solid's element loop per step (cost.internal_forces_s / steps)
    and of the whole process (wall_seconds / steps, set-up and output included),
  - ns per element-step, peak memory,
  - von Mises at the observation node at 1 ms (the accuracy figure: against mesh1),
beside Table 4.1's seconds per step (Archer 6 threads, Apocrita 8 threads).
Passage: one run of ch5_time_window.yaml (6.5 s simulated at Mesh 4), wall time against the 10 min
of issue 3's acceptance 7. It is long (tens of minutes while the scene is in calibration).

Writes DIR/ureter.md and DIR/ureter.csv.
"""
import argparse
import csv
import os
import statistics
import subprocess
import sys

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
MESHES = ['mesh5', 'mesh4', 'mesh3', 'mesh2', 'mesh1']


def table_4_1():
    rows = {}
    with open('/work/shared/reference/table_4_1_solid_meshes.csv') as f:
        lines = [l for l in f if not l.startswith('#')]
    for r in csv.DictReader(lines):
        rows['mesh' + r['mesh']] = r
    return rows


def run(solid, scene, out, sets):
    cmd = [solid, scene, '--out', out]
    for s in sets:
        cmd += ['--set', s]
    p = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    with open(os.path.join(out, 'summary.yaml')) as f:
        s = yaml.safe_load(f)
    if p.returncode != 0 or s.get('status') != 'ok':
        sys.exit(f"ureter_bench: {' '.join(cmd)} failed: {s.get('error')}")
    return s


def loadavg():
    with open('/proc/loadavg') as f:
        return ' '.join(f.read().split()[:3])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--build', required=True)
    ap.add_argument('--out', default=os.path.join(ROOT, 'out', 'bench'))
    ap.add_argument('--reps', type=int, default=3)
    ap.add_argument('--threads', default='1,2')
    ap.add_argument('--passage', action='store_true')
    a = ap.parse_args()
    solid = os.path.join(a.build, 'solid', 'solid')
    threads = [int(t) for t in a.threads.split(',')]
    work = os.path.join(a.out, 'ureter_runs')
    os.makedirs(work, exist_ok=True)
    thesis = table_4_1()
    load0 = loadavg()
    res = {}
    for rep in range(a.reps):
        for m in MESHES:
            for t in threads:
                out = os.path.join(work, f'{m}_t{t}_r{rep}')
                s = run(solid, os.path.join(ROOT, 'configs', 'ch4_mesh.yaml'), out,
                        [f'solid.mesh.resolution={m}', f'solid.threads={t}'])
                res.setdefault((m, t), []).append(s)
    rows = []
    for m in MESHES:
        for t in threads:
            runs = res[(m, t)]
            steps = runs[0]['steps']['solid']
            med = lambda f: statistics.median(f(s) for s in runs)
            rows.append({
                'mesh': m, 'threads': t,
                'elements': runs[0]['resolution']['solid_elements'],
                'nodes': runs[0]['resolution']['solid_nodes'],
                'solid_dt_s': runs[0]['time_step']['solid_dt'], 'steps': steps,
                'loop_ms_per_step': med(lambda s: 1e3 * s['cost']['internal_forces_s'] / steps),
                'process_ms_per_step': med(lambda s: 1e3 * s['wall_seconds'] / steps),
                'ns_per_element_step': med(lambda s: s['cost']['ns_per_element_step']),
                'peak_memory_mb': med(lambda s: s['peak_memory_mb']['solid']),
                'von_mises_Ba': runs[0]['results']['observe_node_von_mises_end'],
                'thesis_elements': thesis[m]['elements'],
                'thesis_dt_s': thesis[m]['solid_dt_s'],
                'thesis_archer_s_per_step': thesis[m]['archer_s_per_step'],
                'thesis_apocrita_s_per_step': thesis[m]['apocrita_s_per_step'],
            })
    fine = {r['threads']: r['von_mises_Ba'] for r in rows if r['mesh'] == 'mesh1'}
    lines = [f"# ureter bench: thesis Table 4.1 mesh study (configs/ch4_mesh.yaml), medians of "
             f"{a.reps} runs", '', f'load average at start {load0}, at end {loadavg()}', '',
             '| mesh | threads | tets (thesis) | dt s (thesis) | loop ms/step | process ms/step | '
             'ns/elem-step | MB | von Mises Ba (vs mesh1) | thesis s/step Archer 6t / Apocrita 8t |',
             '|---|---|---|---|---|---|---|---|---|---|']
    for r in rows:
        err = r['von_mises_Ba'] / fine[r['threads']] - 1
        lines.append(f"| {r['mesh']} | {r['threads']} | {r['elements']} ({r['thesis_elements']}) | "
                     f"{r['solid_dt_s']:.2e} ({r['thesis_dt_s']}) | {r['loop_ms_per_step']:.3f} | "
                     f"{r['process_ms_per_step']:.3f} | {r['ns_per_element_step']:.0f} | "
                     f"{r['peak_memory_mb']:.0f} | {r['von_mises_Ba']:.0f} ({100 * err:+.1f}%) | "
                     f"{r['thesis_archer_s_per_step']} / {r['thesis_apocrita_s_per_step']} |")
    if a.passage:
        out = os.path.join(work, 'passage')
        s = run(solid, os.path.join(ROOT, 'configs', 'ch5_time_window.yaml'), out, [])
        lines += ['', f"passage (ch5_time_window.yaml, {s['resolution']['solid_elements']} tets, "
                      f"{s['steps']['solid']} steps): {s['wall_seconds'] / 60:.1f} min "
                      f"(target 10 min)"]
    text = '\n'.join(lines) + '\n'
    print(text)
    with open(os.path.join(a.out, 'ureter.md'), 'w') as f:
        f.write(text)
    with open(os.path.join(a.out, 'ureter.csv'), 'w', newline='') as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)


if __name__ == '__main__':
    main()
