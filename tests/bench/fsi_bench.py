#!/usr/bin/python3
"""Coupled (FSI) benchmark: what a coupled step of the chapter 6 ureter costs, and where it goes.

usage: fsi_bench.py --build BUILD [--out DIR] [--windows N] [--implicit-windows N] [--full]
                    [--resolutions thesis,coarse]
                    [--schemes explicit,implicit,robin] [--variants multi_direct,conjugate_gradient]
                    [--scene configs/ch6_2_healthy.yaml] [--np-fluid N]

1. the coupled step (one window: the solid's substeps and the fluid's step or, implicit, steps)
   of configs/ch6_2_healthy.yaml at each resolution (`thesis`: Domain 4 + Mesh 4, Table 4.3's
   190 s on 24 + 8 processes; `coarse`: the scene's default), for the explicit scheme and the
   implicit one and the explicit one under the Robin condition (`robin`: coupling.robin 1, the
   forcing's CG only), and for both of the forcing's inner solves (the loop of direct forcing passes,
   multi_direct, and hypre's CG on the points' system, conjugate_gradient): seconds per window
   and its parts (the fluid's steps, of them the pressure solves; the solid's substeps; the
   fluid waiting on the solid and the exchange), fluid steps per window, memory, and the wall
   time one simulated second of the healthy case would take at that pace (Table 4.3: 10^4 x 190 s,
   21 days);
2. the set-up of each (mesh, points, the reduced domain) apart.
The first windows of a run are the start of its transient, not its average: the figures are a
lower bound on the implicit scheme's iterations later on (README "The coupled ureter").

Writes DIR/fsi.md (the printed tables) and DIR/fsi.csv. Runs go to DIR/fsi_runs/ (summaries and
logs kept, fields deleted). See tests/bench/README.md, "fsi".
"""
import argparse
import os
import shutil
import subprocess
import sys
import time

import yaml

from fluid_bench import log, write_csv
from solid_bench import OtherLoad, cpu_model, loadavg

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
SCENE = os.path.join(ROOT, 'configs', 'ch6_2_healthy.yaml')
THESIS_S_PER_STEP = 190.0  # Table 4.3: Domain 4 + Mesh 4, 24 + 8 processes on Apocrita
TARGET_S_PER_STEP = 5.0    # the target on 2 cores


def fluid_dt(scene, resolution):
    doc = yaml.safe_load(open(scene))
    dt = doc['time']['fluid_dt']
    preset = (doc.get('resolutions') or {}).get(resolution) or {}
    dt = preset.get('time.fluid_dt', dt)
    value, unit = (str(dt).split() + ['s'])[:2]
    return float(value) * {'s': 1.0, 'ms': 1e-3, 'us': 1e-6}[unit]


def run_case(build, work, scene, resolution, scheme, variant, windows, np_fluid):
    tag = '%s_%s_%s' % (resolution, scheme, variant)
    out = os.path.join(work, tag)
    shutil.rmtree(out, ignore_errors=True)
    dt = fluid_dt(scene, resolution)
    coupling = {'explicit': '{scheme: explicit, substeps: auto, extrapolation: 1}',
                'robin': '{scheme: explicit, substeps: auto, robin: 1}',
                'implicit': '{scheme: implicit, substeps: auto, tolerance: 1e-3, '
                            'max_iterations: 50, relaxation: 0.1, acceleration: aitken}'}[scheme]
    sets = ['resolution=' + resolution, 'time.end=%.10g s' % (windows * dt),
            'output.series_every=%.10g s' % dt, 'output.fields_every=1 s',
            'coupling=' + coupling, 'fluid.immersed_boundary.method=' + variant]
    cmd = [os.path.join(ROOT, 'run'), scene, '--out', out]
    for s in sets:
        cmd += ['--set', s]
    if np_fluid:
        cmd += ['--np-fluid', str(np_fluid)]
    env = dict(os.environ, UROSIM_BUILD_DIR=os.path.abspath(build))
    t0 = time.time()
    p = subprocess.run(cmd, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True, env=env)
    wall = time.time() - t0
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, 'run.log'), 'w') as f:
        f.write(' '.join(cmd) + '\n' + p.stdout)
    for name in os.listdir(out):
        if name.endswith('.h5'):
            os.remove(os.path.join(out, name))
    path = os.path.join(out, 'summary.yaml')
    s = yaml.safe_load(open(path)) if os.path.exists(path) else {}
    row = {'resolution': resolution, 'scheme': scheme, 'variant': variant, 'windows': windows,
           'fluid_dt_s': dt, 'status': s.get('status', 'no summary'), 'wall_s': wall,
           'error': s.get('error', '')}
    if s.get('status') != 'ok':
        tail = p.stdout.strip().splitlines()[-3:]
        log('  %s: %s (%s)' % (tag, row['status'], row['error'] or ' | '.join(tail)))
        return row
    c, cost, res = s['coupling'], s['cost'], s['resolution']
    w = c['windows']
    fluid_steps_s = cost['coupling_fluid_steps_s']
    # The fluid's pressure solves, per standing step in its timer, are over all its steps.
    pressure_s = cost['pressure_solve_seconds_per_step'] * s['steps']['fluid']
    row.update({
        'fluid_cells': res['fluid_cells'], 'ib_points': res['ib_points'],
        'solid_elements': res['solid_elements'], 'fluid_ranks': res['fluid_ranks'],
        'substeps': c['substeps'], 'fluid_steps_per_window': c['fluid_steps'] / w,
        'capped': c.get('windows_at_iteration_cap', 0),
        'setup_s': s['wall_seconds'] - fluid_steps_s - cost['coupling_fluid_wait_s'],
        's_per_window': (fluid_steps_s + cost['coupling_fluid_wait_s']) / w,
        'fluid_s_per_window': fluid_steps_s / w,
        'pressure_s_per_window': pressure_s / w,
        'solid_s_per_window': cost['coupling_solid_substeps_s'] / w,
        'wait_other_s_per_window': (cost['coupling_fluid_wait_s'] -
                                    cost['coupling_solid_substeps_s']) / w,
        'memory_mb': s['peak_memory_mb'].get('fluid', 0) * res['fluid_ranks'] +
                     s['peak_memory_mb'].get('solid', 0),
    })
    row['days_per_simulated_s'] = row['s_per_window'] / dt / 86400
    log('  %-32s %.2f s/window (fluid %.2f, of it pressure %.2f; solid %.2f), %.1f fluid '
        'steps/window, %d cells, %d points' % (tag, row['s_per_window'], row['fluid_s_per_window'],
                                                row['pressure_s_per_window'],
                                                row['solid_s_per_window'],
                                                row['fluid_steps_per_window'], row['fluid_cells'],
                                                row['ib_points']))
    return row


def fmt(v, spec='%.3g'):
    return '' if v is None or v == '' else (spec % v if isinstance(v, (int, float)) else str(v))


def format_table(rows):
    lines = ['## 1. The coupled step of ch6_2_healthy', '',
             'Seconds per window (one coupled step: the solid\'s substeps and the fluid\'s step, '
             'or steps under the implicit scheme), its parts, and one simulated second at that '
             'pace. Target: at most %.0f s per coupled step on 2 cores at the thesis\'s '
             'resolution; the thesis: %.0f s on 24 + 8 processes (Table 4.3), %.0f days per '
             'simulated second.' % (TARGET_S_PER_STEP, THESIS_S_PER_STEP,
                                    THESIS_S_PER_STEP * 1e4 / 86400), '',
             '| resolution | scheme | forcing solve | status | fluid cells | IB points | solid '
             'tets | substeps | fluid steps / window | s / window | fluid s | of it pressure s '
             '| solid s | wait + exchange s | set-up s | MB | days / simulated s |',
             '|' + '---|' * 17]
    for r in rows:
        ok = r['status'] == 'ok'
        lines.append('| ' + ' | '.join([
            r['resolution'], r['scheme'], r['variant'],
            r['status'] if ok else '%s: %s' % (r['status'], r['error'][:120]),
            fmt(r.get('fluid_cells'), '%d'), fmt(r.get('ib_points'), '%d'),
            fmt(r.get('solid_elements'), '%d'), fmt(r.get('substeps'), '%d'),
            fmt(r.get('fluid_steps_per_window'), '%.1f'), fmt(r.get('s_per_window'), '%.2f'),
            fmt(r.get('fluid_s_per_window'), '%.2f'), fmt(r.get('pressure_s_per_window'), '%.2f'),
            fmt(r.get('solid_s_per_window'), '%.2f'),
            fmt(r.get('wait_other_s_per_window'), '%.2f'), fmt(r.get('setup_s'), '%.1f'),
            fmt(r.get('memory_mb'), '%.0f'), fmt(r.get('days_per_simulated_s'), '%.2f')]) + ' |')
    return lines


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--build', required=True)
    ap.add_argument('--out', default=os.path.join(ROOT, 'out', 'bench'))
    ap.add_argument('--scene', default=SCENE)
    ap.add_argument('--windows', type=int, default=2, help='coupled steps an explicit run (2)')
    ap.add_argument('--implicit-windows', type=int, default=1,
                    help='coupled steps an implicit run (1: at the thesis resolution its window '
                         'is tens of fluid steps)')
    ap.add_argument('--full', action='store_true',
                    help='the implicit scheme with both forcing solves at the thesis resolution '
                         '(multi_direct there caps at every step: hours)')
    ap.add_argument('--resolutions', default='thesis,coarse')
    ap.add_argument('--schemes', default='explicit,implicit,robin')
    ap.add_argument('--variants', default='multi_direct,conjugate_gradient')
    ap.add_argument('--np-fluid', type=int, default=None, help="the fluid's ranks (the scene's)")
    args = ap.parse_args()
    for exe in ('fluid/fluid', 'solid/solid'):
        if not os.access(os.path.join(args.build, exe), os.X_OK):
            sys.exit('fsi_bench: %s/%s not found; build first (./run setup)' % (args.build, exe))
    work = os.path.join(args.out, 'fsi_runs')
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    t_start, load_start, others = time.time(), loadavg(), OtherLoad()
    log('fsi bench: %s, %d windows an explicit run, %d an implicit one; load average %s'
        % (os.path.relpath(args.scene, ROOT), args.windows, args.implicit_windows, load_start))
    rows = []
    for resolution in args.resolutions.split(','):
        for scheme in args.schemes.split(','):
            for variant in args.variants.split(','):
                implicit = scheme == 'implicit'
                if (implicit and resolution == 'thesis' and variant == 'multi_direct' and
                        not args.full):
                    continue
                if scheme == 'robin' and variant != 'conjugate_gradient':
                    continue  # the Robin condition is the CG's (its operator gains a diagonal)
                rows.append(run_case(args.build, work, args.scene, resolution, scheme, variant,
                                     args.implicit_windows if implicit else args.windows,
                                     args.np_fluid))
    header = ['# FSI benchmark', '',
              '%s; %s, %d cpus. Took %.1f min. Other work used %.2f of the cores on average; '
              'load average %s at the start, %s at the end. From t = 0: %d windows an explicit '
              'run, %d an implicit one.'
              % (time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime(t_start)), cpu_model(),
                 os.cpu_count() or 1, (time.time() - t_start) / 60, others.cores(), load_start,
                 loadavg(), args.windows, args.implicit_windows), '']
    text = '\n'.join(header + format_table(rows)) + '\n'
    print(text)
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, 'fsi.md'), 'w') as f:
        f.write(text)
    write_csv(os.path.join(args.out, 'fsi.csv'), rows)
    return 0 if all(r['status'] == 'ok' for r in rows) else 1


if __name__ == '__main__':
    sys.exit(main())
