#!/usr/bin/python3
"""Immersed-boundary benchmark: what the IB's accuracy costs, in five tables.

usage: ib_bench.py --build BUILD [--out DIR] [--quick] [--reps N] [--tables 1,2,3,4,5]
                   [--domains DIR]

1. cost per step against the number of points and the kernel: the rigid IB pipe
   (configs/ib_pipe_poiseuille.yaml, made 0.5 cm long) at 32, 64 and 96 cells across, its first
   10 steps from rest (the forcing loop's work: a wall at rest in a steady flow needs no
   iteration), 2 ranks, for the three kernels and the three ways to solve for the force
   (multi-direct with converged inner pressure solves, the thesis's single pass, hypre's CG):
   seconds per step, the transfer's share (interpolation and spreading), forcing iterations and
   pressure iterations per step, memory;
2. accuracy against cost for the inner-solve variants: the pipe and the duct run to steady state
   at 16 and 32 cells across (the tests' resolutions): the flow rate's error against
   Hagen-Poiseuille and White's series, the slip at the points, seconds per step;
3. the sphere (configs/ib_sphere.yaml) at Re 20 and 100 in boxes 4, 6 and 8 diameters wide
   (d / h = 8), and at d / h = 12 in the 6 d box at Re 20: c_D against the standard drag curve,
   and an estimate for the unbounded stream, c_D fitted linearly in (d / W)^2 (the blockage
   correction of a bluff body scales with the area ratio) over the three boxes;
4. the ureter's rigid lumen (configs/ch4_fluid_domain.yaml) on the reduced domain at the
   Domain 1, 3 and 4 grids of Table 4.2, 10 steps on 2 ranks: cells kept of the box's, blocks,
   points, memory, seconds per step and its parts;
5. the ch4_fluid_domains study (./run sweep configs/sweeps/ch4_fluid_domains.yaml, hours), read
   from its out dir (--domains, default out/ch4_fluid_domains): the centre line's largest speed
   and the lumen's flow rate against the grid, the change from the domain before, and the cost.

Writes DIR/ib.md (the printed tables) and DIR/ib.csv. Runs go to DIR/ib_runs/ (summaries kept,
fields deleted). See tests/bench/README.md, "ib".
"""
import argparse
import os
import statistics
import time

import numpy as np
import yaml

from fluid_bench import build_info, check, log, prepare_runs, run_warnings, write_csv
from solid_bench import OtherLoad, cpu_model, loadavg

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
CONFIGS = os.path.join(ROOT, 'configs')
PIPE = os.path.join(CONFIGS, 'ib_pipe_poiseuille.yaml')
DUCT = os.path.join(CONFIGS, 'ib_duct.yaml')
SPHERE = os.path.join(CONFIGS, 'ib_sphere.yaml')
URETER = os.path.join(CONFIGS, 'ch4_fluid_domain.yaml')

KERNELS = ['roma_3', 'peskin_4', 'peskin_4_cosine']
# (label, the scene's immersed_boundary keys)
VARIANTS = [('loop, converged', ['fluid.immersed_boundary.method=multi_direct']),
            ('loop, single pass', ['fluid.immersed_boundary.method=multi_direct',
                                   'fluid.immersed_boundary.inner_solve=single_pass']),
            ('CG', ['fluid.immersed_boundary.method=conjugate_gradient'])]
PIPE_DT = 0.01  # s, the pipe and duct scenes' fluid_dt
COST_STEPS = 10
# Table 4.2's box cells (errata.md: dz = 22.5 cm / nz).
DOMAINS = {1: (32, 224, 480), 2: (32, 224, 448), 3: (64, 448, 480), 4: (64, 448, 680),
           5: (64, 448, 960), 6: (128, 768, 640), 7: (128, 768, 960)}
URETER_DT = 1e-4


def across_sets(n, length, end=None):
    """The pipe or duct scene (diameter or side 1 cm) at n cells across, the box 5 cells beyond
    the wall, `length` cm (at least 4 cells) along its periodic axis; `end` s simulated (None:
    the scene's, to steady)."""
    h = 1.0 / n
    half = (n / 2 + 5) * h
    nz = max(4, round(length / h))
    sets = ['fluid.grid.cells=[%d, %d, %d]' % (n + 10, n + 10, nz),
            'fluid.grid.lower=[%.10g cm, %.10g cm, 0]' % (-half, -half),
            'fluid.grid.upper=[%.10g cm, %.10g cm, %.10g cm]' % (half, half, nz * h)]
    if end is not None:
        sets.append('time.end=%.10g s' % end)
    return sets


def run_row(run, extra):
    s = run['summary']
    ib = s.get('immersed_boundary', {})
    per = run.get('step_seconds') or []
    steps = s['steps']['fluid']
    row = {'cells': s['resolution']['fluid_cells'], 'points': s['resolution'].get('ib_points'),
           'steps': steps,
           's_per_step': statistics.median(per) if per else s['cost']['seconds_per_step'],
           'timer_s_per_step': s['cost']['seconds_per_step'],
           'transfer_s_per_step': s['cost'].get('ib_transfer_seconds_per_step'),
           'pressure_s_per_step': s['cost']['pressure_solve_seconds_per_step'],
           'forcing_iterations': ib.get('iterations_mean'),
           'pressure_iterations_per_step': ib.get('pressure_iterations_per_step'),
           'slip_max': ib.get('slip_max'), 'steps_at_cap': ib.get('steps_at_cap'),
           'memory_mb': sum(run['rank_mb']), 'wall_s': s['wall_seconds']}
    row.update(extra)
    return row


def median_rows(rows, keys):
    """One row from repeats: medians of the timings, the rest from the first."""
    out = dict(rows[0])
    for k in keys:
        vals = [r[k] for r in rows if r.get(k) is not None]
        out[k] = statistics.median(vals) if vals else None
    out['reps'] = len(rows)
    return out


TIMED = ['s_per_step', 'timer_s_per_step', 'transfer_s_per_step', 'pressure_s_per_step', 'wall_s',
         'memory_mb']


# ---------------------------------------------------------------------------------------------
# Table 1: cost against points, kernel and inner solve

def table_cost(fluid, sizes, reps):
    rows = []
    configs = []
    for n in sizes:
        for label, sets in VARIANTS:
            configs.append((n, 'peskin_4', label, sets))
    mid = sizes[len(sizes) // 2]
    for kernel in KERNELS:
        if kernel != 'peskin_4':
            configs.append((mid, kernel, VARIANTS[0][0], VARIANTS[0][1]))
    for n, kernel, label, sets in configs:
        runs = []
        for rep in range(reps):
            tag = 'cost_%d_%s_%s_%d' % (n, kernel, label.replace(', ', '_').replace(' ', '_'), rep)
            run = fluid.run(PIPE, 2, across_sets(n, 0.5, COST_STEPS * PIPE_DT) + sets +
                            ['fluid.immersed_boundary.kernel=' + kernel], tag, PIPE_DT)
            check(run, 'pipe %d across, %s, %s' % (n, kernel, label))
            runs.append(run_row(run, {'table': 'cost', 'across': n, 'kernel': kernel,
                                      'variant': label}))
        row = median_rows(runs, TIMED)
        log('  pipe %3d across, %-15s %-18s %6d points: %.3f s/step (transfer %.3f), '
            '%.1f forcing it., %.0f pressure it./step'
            % (n, kernel, label, row['points'], row['s_per_step'], row['transfer_s_per_step'] or 0,
               row['forcing_iterations'], row['pressure_iterations_per_step']))
        rows.append(row)
    return rows


def format_cost(rows, reps):
    out = ['## 1. Cost of the IB per step: points, kernel, inner solve',
           '',
           'The rigid IB pipe (configs/ib_pipe_poiseuille.yaml, 0.5 cm long, periodic), its first '
           '%d steps from rest (dt 10 ms, Crank-Nicolson), 2 ranks, medians of %d run(s): seconds '
           'per step after the first (from the progress lines), the IB transfer\'s part '
           '(interpolation and spreading of every forcing iteration, cost.ib_transfer), the '
           'pressure solves\' part, forcing iterations and pressure (PFMG-CG) iterations per '
           'step, slip at the end over the flow\'s speed, peak memory of both ranks.'
           % (COST_STEPS, reps), '',
           '| across | cells | points | kernel | force from | s/step | transfer s/step | '
           'pressure s/step | forcing it./step | pressure it./step | slip max | MB |',
           '|---:|---:|---:|---|---|---:|---:|---:|---:|---:|---:|---:|']
    for r in rows:
        out.append('| %d | %d | %d | %s | %s | %.3f | %.4f | %.3f | %.1f | %.0f | %.1e | %.0f |'
                   % (r['across'], r['cells'], r['points'], r['kernel'], r['variant'],
                      r['s_per_step'], r['transfer_s_per_step'] or 0, r['pressure_s_per_step'],
                      r['forcing_iterations'], r['pressure_iterations_per_step'], r['slip_max'],
                      r['memory_mb']))
    return out


# ---------------------------------------------------------------------------------------------
# Table 2: accuracy against cost of the inner solve

def table_accuracy(fluid, sizes, reps):
    rows = []
    for scene, name in ((PIPE, 'pipe'), (DUCT, 'duct')):
        for n in sizes:
            for label, sets in VARIANTS:
                runs = []
                for rep in range(reps):
                    tag = 'acc_%s_%d_%s_%d' % (name, n, label.replace(', ', '_').replace(' ', '_'),
                                               rep)
                    run = fluid.run(scene, 2, across_sets(n, 4.0 / n) + sets, tag, PIPE_DT)
                    check(run, '%s %d across, %s' % (name, n, label))
                    res = run['summary']['results']
                    runs.append(run_row(run, {
                        'table': 'accuracy', 'case': name, 'across': n, 'variant': label,
                        'flow_rate_error': res['flow_rate_relative_error'],
                        'wall_slip': res['wall_slip']}))
                row = median_rows(runs, TIMED)
                log('  %s %d across, %-18s: Q error %.3f%%, slip %.1e, %.3f s/step'
                    % (name, n, label, 100 * row['flow_rate_error'], row['wall_slip'],
                       row['timer_s_per_step']))
                rows.append(row)
    return rows


def format_accuracy(rows, reps):
    out = ['## 2. Accuracy against cost: how the force is found',
           '',
           'The rigid IB pipe and square duct (configs/ib_pipe_poiseuille.yaml, ib_duct.yaml: '
           'Stokes flow from rest to 1 s, 100 steps, 4 cells along the periodic axis), 2 ranks, '
           'medians of %d run(s). Error: the lumen\'s flow rate against Hagen-Poiseuille and '
           'White\'s series; slip: max |I(u) - V| at the points at the end over the mean speed '
           '(the tests demand 1e-3); seconds per step over the whole run (the fluid\'s timer).'
           % reps, '',
           '| case | across | force from | flow-rate error | slip / mean speed | forcing it./step '
           '| pressure it./step | s/step | wall s |',
           '|---|---:|---|---:|---:|---:|---:|---:|---:|']
    for r in rows:
        out.append('| %s | %d | %s | %.3f%% | %.1e | %.2f | %.1f | %.4f | %.1f |'
                   % (r['case'], r['across'], r['variant'], 100 * r['flow_rate_error'],
                      r['wall_slip'], r['forcing_iterations'], r['pressure_iterations_per_step'],
                      r['timer_s_per_step'], r['wall_s']))
    return out


# ---------------------------------------------------------------------------------------------
# Table 3: the sphere's drag and the box

def sphere_sets(re, widths, per_d):
    """d = 1 cm, U = 1 cm/s, rho = 1: mu = 1 / Re. The box: 3 d upstream, 8 d downstream,
    `widths` d across."""
    w = widths / 2.0
    return ['fluid.viscosity=%.10g P' % (1.0 / re),
            'fluid.grid.cells=[%d, %d, %d]' % (11 * per_d, widths * per_d, widths * per_d),
            'fluid.grid.lower=[-3 cm, %.10g cm, %.10g cm]' % (-w, -w),
            'fluid.grid.upper=[8 cm, %.10g cm, %.10g cm]' % (w, w)]


def table_sphere(fluid, cases):
    rows = []
    for re, widths, per_d in cases:
        run = fluid.run(SPHERE, 2, sphere_sets(re, widths, per_d),
                        'sphere_re%d_w%d_h%d' % (re, widths, per_d), 1.0)
        check(run, 'sphere Re %d, %d d box, d/h %d' % (re, widths, per_d))
        res = run['summary']['results']
        row = run_row(run, {'table': 'sphere', 're': re, 'width_d': widths, 'd_over_h': per_d,
                            'drag_coefficient': res['drag_coefficient'],
                            'standard': res['drag_coefficient_standard'],
                            'blockage': res['blockage_ratio'],
                            'time_s': res['final_time']})
        row['s_per_step'] = row['timer_s_per_step']
        log('  sphere Re %d, %d d box, d/h %d: c_D %.3f (standard %.3f, %+.1f%%), %d steps, '
            '%.0f s' % (re, widths, per_d, row['drag_coefficient'], row['standard'],
                        100 * (row['drag_coefficient'] / row['standard'] - 1), row['steps'],
                        row['wall_s']))
        rows.append(row)
    return rows


def sphere_extrapolation(rows):
    """Per Re at the coarsest d / h: c_D = c_inf + k (d / W)^2 fitted over the boxes."""
    out = {}
    for re in sorted({r['re'] for r in rows}):
        per_d = min(r['d_over_h'] for r in rows if r['re'] == re)
        pts = [(r['blockage'] ** 2, r['drag_coefficient']) for r in rows
               if r['re'] == re and r['d_over_h'] == per_d]
        if len(pts) >= 2:
            x, y = np.array(pts).T
            k, c = np.polyfit(x, y, 1)
            fit = c + k * x
            out[re] = {'c_inf': c, 'slope': k, 'residual': float(np.max(np.abs(fit - y))),
                       'boxes': len(pts), 'd_over_h': per_d}
    return out


def format_sphere(rows):
    out = ['## 3. The sphere: drag against the standard curve, and the box',
           '',
           'configs/ib_sphere.yaml (d 1 cm, U 1 cm/s, free-slip sides, 3 d upstream, 8 d '
           'downstream, Crank-Nicolson, auto dt at safety 0.5) run to steady state (kinetic '
           'energy still to 1e-5 per unit time) or 12 s, 2 ranks, one run each. Standard: Clift, '
           'Grace & Weber (validation.md). Blockage d / W: the box\'s side W.', '',
           '| Re | W / d | d / h | cells | points | c_D | standard | difference | steps | '
           's/step | wall s | MB |',
           '|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|']
    for r in rows:
        out.append('| %d | %d | %d | %d | %d | %.3f | %.3f | %+.1f%% | %d | %.2f | %.0f | %.0f |'
                   % (r['re'], r['width_d'], r['d_over_h'], r['cells'], r['points'],
                      r['drag_coefficient'], r['standard'],
                      100 * (r['drag_coefficient'] / r['standard'] - 1), r['steps'],
                      r['timer_s_per_step'], r['wall_s'], r['memory_mb']))
    ext = sphere_extrapolation(rows)
    if ext:
        out += ['', 'Unbounded estimate: c_D = c_inf + k (d / W)^2 fitted over the boxes at one '
                    'd / h (largest misfit of the line in the last column):', '',
                '| Re | d / h | boxes | c_inf | standard | difference | k | misfit |',
                '|---:|---:|---:|---:|---:|---:|---:|---:|']
        for re, e in ext.items():
            std = next(r['standard'] for r in rows if r['re'] == re)
            out.append('| %d | %d | %d | %.3f | %.3f | %+.1f%% | %.2f | %.3f |'
                       % (re, e['d_over_h'], e['boxes'], e['c_inf'], std,
                          100 * (e['c_inf'] / std - 1), e['slope'], e['residual']))
    return out


# ---------------------------------------------------------------------------------------------
# Table 4: the ureter lumen on the reduced domain

def table_ureter(fluid, domains, reps):
    rows = []
    for dom in domains:
        cells = DOMAINS[dom]
        runs = []
        for rep in range(reps):
            run = fluid.run(URETER, 2, ['fluid.grid.cells=[%d, %d, %d]' % cells,
                                        'time.end=%.10g s' % (COST_STEPS * URETER_DT),
                                        'time.fluid_dt=%.10g s' % URETER_DT,
                                        'output.series_every=%.10g s' % (COST_STEPS * URETER_DT)],
                            'ureter_d%d_%d' % (dom, rep), URETER_DT)
            check(run, 'ureter Domain %d' % dom)
            s = run['summary']
            runs.append(run_row(run, {
                'table': 'ureter', 'domain': dom, 'box_cells': s['resolution']['fluid_box_cells'],
                'blocks': s['resolution']['fluid_blocks'],
                'viscous_s_per_step': s['cost']['viscous_solve_seconds_per_step'],
                'pressure_method': s['pressure_solver']['method'],
                'ib_method': s['immersed_boundary']['method'], 'setup_s': s['cost']['setup_seconds']}))
        row = median_rows(runs, TIMED + ['viscous_s_per_step', 'setup_s'])
        log('  ureter Domain %d: %d of %d cells (%.1f%%), %d points, %.2f s/step, %.0f MB'
            % (dom, row['cells'], row['box_cells'], 100.0 * row['cells'] / row['box_cells'],
               row['points'], row['s_per_step'], row['memory_mb']))
        rows.append(row)
    return rows


def format_ureter(rows, reps):
    out = ['## 4. The ureter lumen on the reduced domain (Table 4.2\'s grids)',
           '',
           'configs/ch4_fluid_domain.yaml (the default ureter\'s rigid lumen, 1 cmH2O on its '
           'opening, the blocks of 8^3 cells the kernels reach), its first %d steps of 1e-4 s '
           'from rest, 2 ranks, medians of %d run(s). The IB solves for its force by CG '
           '(conjugate_gradient), the pressure by BoomerAMG-CG; seconds per step after the '
           'first; memory: peak of both ranks.' % (COST_STEPS, reps), '',
           '| Domain | box cells | cells kept | blocks | points | s/step | pressure s | '
           'transfer s | viscous s | forcing it./step | pressure it./step | set-up s | MB |',
           '|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|']
    for r in rows:
        out.append('| %d | %d | %d (%.1f%%) | %d | %d | %.2f | %.2f | %.3f | %.3f | %.1f | %.0f | '
                   '%.1f | %.0f |'
                   % (r['domain'], r['box_cells'], r['cells'], 100.0 * r['cells'] / r['box_cells'],
                      r['blocks'], r['points'], r['s_per_step'], r['pressure_s_per_step'],
                      r['transfer_s_per_step'] or 0, r['viscous_s_per_step'],
                      r['forcing_iterations'], r['pressure_iterations_per_step'], r['setup_s'],
                      r['memory_mb']))
    return out


# ---------------------------------------------------------------------------------------------
# Table 5: the ch4_fluid_domains study, from its out dir

def table_domains(directory):
    rows = []
    if not os.path.isdir(directory):
        return rows
    for case in sorted(os.listdir(directory)):
        path = os.path.join(directory, case, 'summary.yaml')
        scene = os.path.join(directory, case, 'scene.yaml')
        if not os.path.exists(path) or not os.path.exists(scene):
            continue
        s = yaml.safe_load(open(path))
        sc = yaml.safe_load(open(scene))
        cells = tuple(sc['fluid']['grid']['cells'])
        dom = next((d for d, c in DOMAINS.items() if c == cells), None)
        row = {'table': 'domains', 'case': case, 'domain': dom, 'status': s.get('status'),
               'box_cells': s.get('resolution', {}).get('fluid_box_cells'),
               'cells': s.get('resolution', {}).get('fluid_cells'),
               'points': s.get('resolution', {}).get('ib_points')}
        if s.get('status') == 'ok':
            r = s['results']
            row.update({'time_s': r['final_time'],
                        'u_max': r['lumen_centre_line_max_velocity'],
                        'u_max_at': r['lumen_centre_line_max_at'],
                        'section_mean': r['lumen_bolus_velocity_section_mean'],
                        'q_middle': r['lumen_flow_rate_middle'], 'q_min': r['lumen_flow_rate_min'],
                        'q_max': r['lumen_flow_rate_max'], 'steps': s['steps']['fluid'],
                        's_per_step': s['cost']['seconds_per_step'], 'wall_s': s['wall_seconds'],
                        'memory_mb': s['peak_memory_mb']['fluid'],
                        'slip_max': s['immersed_boundary']['slip_max']})
        else:
            row['error'] = s.get('error')
        rows.append(row)
    rows.sort(key=lambda r: (r['domain'] or 99, r['case']))
    return rows


def format_domains(rows, directory):
    out = ['## 5. ch4_fluid_domains: the centre line\'s speed against the grid (Table 4.2, '
           'Fig 4.9)', '',
           'From %s (./run sweep configs/sweeps/ch4_fluid_domains.yaml): the rigid default '
           'lumen, 1 cmH2O on its opening, dt 1e-4 s, compared at one simulated time. Change: '
           'against the domain before. Memory: rank 0\'s peak.' % directory, '']
    if not rows:
        return out + ['(no cases found: run the sweep first)']
    out += ['| Domain | box cells | cells kept | points | t s | centre-line max cm/s | change | '
            'at cm | section mean cm/s | Q middle cm3/s | Q min / max | slip | s/step | wall s | '
            'MB |', '|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|']
    prev = None
    for r in rows:
        if r['status'] != 'ok':
            out.append('| %s | %s | | | | %s | | | | | | | | | |'
                       % (r['domain'], r['box_cells'], (r.get('error') or r['status'])[:80]))
            continue
        change = '' if prev is None else '%+.1f%%' % (100 * (r['u_max'] / prev - 1))
        out.append('| %s | %d | %d | %d | %.3g | %.4f | %s | %.2f | %.4f | %.3e | %.2f / %.2f | '
                   '%.1e | %.2f | %.0f | %.0f |'
                   % (r['domain'], r['box_cells'], r['cells'], r['points'], r['time_s'],
                      r['u_max'], change, r['u_max_at'], r['section_mean'], r['q_middle'],
                      r['q_min'] / r['q_middle'], r['q_max'] / r['q_middle'], r['slip_max'],
                      r['s_per_step'], r['wall_s'], r['memory_mb']))
        prev = r['u_max']
    return out


# ---------------------------------------------------------------------------------------------

def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--build', required=True)
    ap.add_argument('--out', default=os.path.join(ROOT, 'out', 'bench'))
    ap.add_argument('--quick', action='store_true',
                    help='a check that it runs: small sizes, 1 repeat, one sphere, Domain 1 only')
    ap.add_argument('--reps', type=int, default=None, help='repeats per timed configuration (3)')
    ap.add_argument('--tables', default='1,2,3,4,5', help='which tables to run (1,2,3,4,5)')
    ap.add_argument('--domains', default=os.path.join(ROOT, 'out', 'ch4_fluid_domains'),
                    help='the ch4_fluid_domains sweep\'s out dir (table 5)')
    args = ap.parse_args()
    reps = args.reps or (1 if args.quick else 3)
    tables = {int(x) for x in args.tables.split(',')}
    fluid, exe = prepare_runs(args.build, args.out, 'ib')
    built_at_start = os.path.getmtime(exe)
    t_start, load_start, others = time.time(), loadavg(), OtherLoad()
    log('ib bench: tables %s, %d repeat(s)%s; load average %s'
        % (sorted(tables), reps, ', quick' if args.quick else '', load_start))

    cost_sizes = [16, 32] if args.quick else [32, 64, 96]
    acc_sizes = [16] if args.quick else [16, 32]
    spheres = ([(20, 4, 6)] if args.quick else
               [(20, 4, 8), (20, 6, 8), (20, 8, 8), (100, 4, 8), (100, 6, 8), (100, 8, 8),
                (20, 6, 12)])
    domains = [1] if args.quick else [1, 3, 4]
    timings, lines, rows = {}, [], []

    def timed(name, number, table, fmt):
        if number not in tables:
            return
        t0 = time.time()
        log('table %d: %s' % (number, name))
        got = table()
        timings[name] = time.time() - t0
        rows.extend(got)
        lines.extend([''] + fmt(got))

    timed('cost', 1, lambda: table_cost(fluid, cost_sizes, reps), lambda r: format_cost(r, reps))
    timed('accuracy', 2, lambda: table_accuracy(fluid, acc_sizes, 1),
          lambda r: format_accuracy(r, 1))
    timed('sphere', 3, lambda: table_sphere(fluid, spheres), format_sphere)
    timed('ureter', 4, lambda: table_ureter(fluid, domains, 1 if args.quick else 2),
          lambda r: format_ureter(r, 1 if args.quick else 2))
    timed('domains', 5, lambda: table_domains(args.domains),
          lambda r: format_domains(r, args.domains))

    busy = others.cores()
    header = ['# IB benchmark', '',
              '%s; %s, %d cpus; %s. Took %.1f min (%s). Other work used %.2f of the cores on '
              'average; load average (1, 5, 15 min) %s at the start, %s at the end.'
              % (time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime(t_start)), cpu_model(),
                 os.cpu_count() or 1, build_info(exe), (time.time() - t_start) / 60,
                 ', '.join('%s %.1f' % (k, v / 60) for k, v in timings.items()), busy, load_start,
                 loadavg())]
    header += run_warnings(exe, built_at_start, busy,
                           'the timings are slowed by the other work sharing the cores')
    text = '\n'.join(header + lines) + '\n'
    print()
    print(text)
    with open(os.path.join(args.out, 'ib.md'), 'w') as f:
        f.write(text)
    write_csv(os.path.join(args.out, 'ib.csv'), rows)
    log('wrote %s and %s' % (os.path.join(args.out, 'ib.md'), os.path.join(args.out, 'ib.csv')))


if __name__ == '__main__':
    main()
