#!/usr/bin/python3
"""Solid benchmark: cost per element-step and Lame accuracy of the thick-walled tube, per mesh.

usage: solid_bench.py --build BUILD [--out DIR] [--quick] [--meshes 0,2] [--reps N] [--steps N]
                      [--no-peer] [--peer-meshes coarse:1000,fine:500]

For each tube mesh near the element counts of thesis Table 4.1 (ri 0.2 cm, ro 0.3 cm, L 8 cm,
elements = 6 * around * through * along, dz about the mid-wall arc length):
  (a) cost: fixed-length dynamic runs (solid.solve.mode=dynamic, time.end = steps * dt) on 1 and
      2 threads, each repeated and the median taken:
        - internal forces: cost.ns_per_element_step of the solid's own timer;
        - whole process: wall_seconds / steps / elements (set-up and output included);
        - march: (wall(long) - wall(short)) / (steps difference) / elements, so set-up, mesh
          generation and output cancel out; this is the figure to set beside CalculiX's
          per-increment cost, which the peer script takes from the same kind of difference;
      and peak memory (peak_memory_mb.solid of the long 1-thread run);
  (b) accuracy: the quasi-static (dynamic relaxation) solve at 1 Ba external pressure, clamped
      ends against the plane-strain Lame u_r(ro), axially free ends (xy) against the open-ended
      Lame u_r(ro) (/work/shared/reference/validation.md).
Then the CalculiX peer (tube_explicit.sh: gmsh C3D4 + ccx explicit) on its own meshes, beside
our figures at the nearest element count; our solver is also run on structured meshes sized to
the peer's tet counts so each pair is at (near) equal element count.

Writes DIR/solid.md (the printed tables) and DIR/solid.csv (one row per mesh and code).
"""
import argparse
import csv
import math
import os
import re
import resource
import shutil
import statistics
import subprocess
import sys
import time

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SCENE = os.path.join(ROOT, 'configs', 'thick_tube_linear.yaml')

# Tube and wall (configs/thick_tube_linear.yaml; checked against the scene below).
RI, RO, LENGTH = 0.2, 0.3, 8.0
E, NU = 50000.0, 0.35

# Meshes near thesis Table 4.1 (5039, 6700, 18000, 33930, 88608 tets): (around, through, along).
# Cells are ~cubic: dz = 8/along ~ mid-wall arc 2 pi 0.25/around; through 1-3 across the 0.1 cm wall.
TABLE_4_1 = [(5039, (12, 1, 70)), (6700, (14, 1, 80)), (18000, (18, 2, 83)),
             (33930, (24, 2, 118)), (88608, (32, 3, 154))]
# Thesis Table 4.1, mesh 1 (88,608 elements): seconds per solid step and threads.
THESIS = {'apocrita': (30.0, 8), 'archer': (9.0, 6), 'elements': 88608}
# Thesis Table 4.1, every mesh: elements -> seconds per solid step on Apocrita (8 threads) and
# Archer (6 threads) (/work/shared/reference/table_4_1_solid_meshes.csv).
THESIS_S_PER_STEP = {88608: (30.0, 9.0), 33930: (20.0, 4.0), 18000: (12.0, 3.0),
                     6700: (4.0, 1.5), 5039: (1.3, 0.3)}
TARGET_NS = 200.0  # ns per element-step on one core

# CalculiX peer: its meshes, and increments of its long run (defaults of RESULTS.md).
PEER_MESHES = [('coarse', 1000), ('fine', 500)]
PEER_INC_FRACTION = 0.9  # RESULTS.md: ccx takes ~0.9 N increments, the script divides by N
# RESULTS.md's corrected ns per element-increment (2026-12-13 14:27-14:55 UTC, peers run one at a
# time, on a KVM guest with an Intel Xeon family 6 model 167), printed beside this run's; the guest
# this runs on may have another CPU (see the cpu in the table header).
PEER_RECORDED = {'coarse': 2441.0, 'fine': 3682.0}


def lame_plane_strain(r, pi=0.0, po=1.0):
    a = RO**2 - RI**2
    return (1 + NU) / E * ((1 - 2 * NU) * (pi * RI**2 - po * RO**2) / a * r
                           + (pi - po) * RI**2 * RO**2 / (a * r))


def lame_open(r, pi=0.0, po=1.0):
    a = RO**2 - RI**2
    return ((1 - NU) / E * (pi * RI**2 - po * RO**2) / a * r
            + (1 + NU) / E * (pi - po) * RI**2 * RO**2 / (a * r))


def mesh_for(target):
    """A ~cubic structured tube mesh (around, through, along) with about `target` tets."""
    best = None
    for t in (1, 2, 3, 4):
        for a in range(8, 80):
            along = max(1, round(target / (6.0 * a * t)))
            n = 6 * a * t * along
            arc, dz, dr = 2 * math.pi * 0.25 / a, LENGTH / along, (RO - RI) / t
            shape = max(arc, dz, dr) / min(arc, dz, dr)
            score = (abs(n - target) / target > 0.02, shape, abs(n - target))
            if best is None or score < best[0]:
                best = (score, (a, t, along))
    return best[1]


def cpu_model():
    try:
        for line in open('/proc/cpuinfo'):
            if line.startswith('model name'):
                return line.split(':', 1)[1].strip()
    except OSError:
        pass
    return 'unknown cpu'


def loadavg():
    with open('/proc/loadavg') as f:
        return ' '.join(f.read().split()[:3])


class OtherLoad:
    """Cores used by other work while we ran: all busy CPU time (/proc/stat) minus our children's."""

    def __init__(self):
        self.t0, self.busy0, self.ours0 = time.time(), self._busy(), self._ours()

    @staticmethod
    def _busy():
        with open('/proc/stat') as f:
            v = [int(x) for x in f.readline().split()[1:]]
        # user nice system idle iowait irq softirq steal: everything but idle and iowait
        return (sum(v[:8]) - v[3] - v[4]) / os.sysconf('SC_CLK_TCK')

    @staticmethod
    def _ours():
        r = resource.getrusage(resource.RUSAGE_CHILDREN)
        s = resource.getrusage(resource.RUSAGE_SELF)
        return r.ru_utime + r.ru_stime + s.ru_utime + s.ru_stime

    def cores(self):
        wall = max(1e-9, time.time() - self.t0)
        return max(0.0, (self._busy() - self.busy0) - (self._ours() - self.ours0)) / wall


class Runner:
    def __init__(self, solid, workdir):
        self.solid, self.workdir, self.count = solid, workdir, 0

    def run(self, mesh, sets, tag):
        self.count += 1
        out = os.path.join(self.workdir, '%03d_%s' % (self.count, tag))
        a, t, l = mesh
        cmd = [self.solid, SCENE, '--out', out,
               '--set', 'solid.mesh.around=%d' % a, '--set', 'solid.mesh.through=%d' % t,
               '--set', 'solid.mesh.along=%d' % l]
        for s in sets:
            cmd += ['--set', s]
        p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        path = os.path.join(out, 'summary.yaml')
        summary = yaml.safe_load(open(path)) if os.path.exists(path) else {}
        if p.returncode != 0 or summary.get('status') != 'ok':
            sys.exit('solid_bench: run failed (exit %d): %s\n%s' % (p.returncode, ' '.join(cmd),
                                                                     p.stdout[-2000:]))
        # Keep the summary, drop the fields (tens of MB per large run).
        for f in os.listdir(out):
            if f not in ('summary.yaml', 'scene.yaml', 'series.csv'):
                os.remove(os.path.join(out, f))
        return summary


def dynamic_sets(dt, steps, threads):
    # ceil(end/dt - 1e-9) steps are taken: end = (steps - 0.5) dt gives exactly `steps`.
    return ['solid.solve={mode: dynamic}', 'time.end=%.12g' % ((steps - 0.5) * dt),
            'solid.threads=%d' % threads]


def bench_mesh(runner, mesh, steps, reps, threads_list, lame_threads, log):
    a, t, l = mesh
    probe = runner.run(mesh, dynamic_sets(1.0, 1, 1) + ['time.end=1e-9'], 'probe')
    dt = probe['time_step']['solid_dt']
    tets = probe['resolution']['solid_elements']
    nodes = probe['resolution']['solid_nodes']
    assert tets == 6 * a * t * l, (tets, mesh)
    # The same work per run on every mesh (about 13.6 M element-steps, 1-3 s): small meshes run
    # more steps, so the march difference is not lost in process start-up noise.
    steps = min(2000, max(steps, round(steps * 34000 / tets)))
    short = max(1, steps // 5)
    row = {'mesh': '%dx%dx%d' % mesh, 'tets': tets, 'nodes': nodes, 'dt_s': dt,
           'steps': steps, 'short_steps': short}
    log('mesh %s: %d tets, %d nodes, dt %.3e s; cost runs %d and %d steps x %d, threads %s'
        % (row['mesh'], tets, nodes, dt, steps, short, reps, threads_list))
    samples = {(th, n): [] for th in threads_list for n in (steps, short)}
    for _ in range(reps):  # interleaved, so a change of machine load hits every figure alike
        for th in threads_list:
            for n in (steps, short):
                s = runner.run(mesh, dynamic_sets(dt, n, th), 'dyn%d_t%d' % (n, th))
                assert s['steps']['solid'] == n, (s['steps'], n)
                samples[(th, n)].append(s)
    for th in threads_list:
        longs, shorts = samples[(th, steps)], samples[(th, short)]
        med = lambda xs: statistics.median(xs)
        row['if_ns_t%d' % th] = med([s['cost']['ns_per_element_step'] for s in longs])
        row['if_ns_t%d_runs' % th] = [s['cost']['ns_per_element_step'] for s in longs]
        row['march_ns_t%d_runs' % th] = [1e9 * (a['wall_seconds'] - b['wall_seconds']) /
                                         (steps - short) / tets for a, b in zip(longs, shorts)]
        w_long = med([s['wall_seconds'] for s in longs])
        w_short = med([s['wall_seconds'] for s in shorts])
        row['proc_ns_t%d' % th] = 1e9 * w_long / steps / tets
        row['march_ns_t%d' % th] = 1e9 * (w_long - w_short) / (steps - short) / tets
        row['wall_long_s_t%d' % th] = w_long
        row['wall_short_s_t%d' % th] = w_short
        row['mb_t%d' % th] = med([s['peak_memory_mb']['solid'] for s in longs])
    t1, t2 = threads_list[0], threads_list[-1]
    row['if_speedup'] = row['if_ns_t%d' % t1] / row['if_ns_t%d' % t2]
    row['march_speedup'] = row['march_ns_t%d' % t1] / row['march_ns_t%d' % t2]
    row['mb'] = row['mb_t%d' % t1]

    exact = {'clamped': lame_plane_strain(RO), 'free': lame_open(RO)}
    for name, comp in (('clamped', 'xyz'), ('free', 'xy')):
        s = runner.run(mesh, ['solid.effects.2.external_pressure.pressure=1 Ba',
                              'solid.effects.0.fixed_nodes.components=%s' % comp,
                              'solid.threads=%d' % lame_threads], 'lame_' + name)
        assert s['solve']['converged'], s['solve']
        u = s['results']['outer_radial_displacement_mid']
        row['ur_' + name] = u
        row['ur_exact_' + name] = exact[name]
        row['err_' + name] = u / exact[name] - 1
        row['lame_s_' + name] = s['wall_seconds']
        row['lame_steps_' + name] = s['solve']['steps']
    log('  internal forces %.1f / %.1f ns (1/2 thr), march %.1f / %.1f ns, %.1f MB; Lame error '
        'clamped %+.2f%%, free %+.2f%% (%.1f s, %.1f s)'
        % (row['if_ns_t%d' % t1], row['if_ns_t%d' % t2], row['march_ns_t%d' % t1],
           row['march_ns_t%d' % t2], row['mb'], 100 * row['err_clamped'], 100 * row['err_free'],
           row['lame_s_clamped'], row['lame_s_free']))
    return row


def run_peer(script, mesh, ninc, rundir, log):
    env = dict(os.environ, PEERS_RUN_DIR=rundir)
    log('CalculiX peer: %s %s %d 1 (run dir %s)' % (script, mesh, ninc, rundir))
    t0 = time.time()
    p = subprocess.run(['bash', script, str(mesh), str(ninc), '1'], stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True, env=env)
    os.makedirs(rundir, exist_ok=True)
    if p.returncode != 0:
        log('  peer failed (exit %d):\n%s' % (p.returncode, p.stdout[-1500:]))
        return None
    text = p.stdout
    with open(os.path.join(rundir, 'calculix_%s.log' % mesh), 'w') as f:
        f.write(text)
    fig = {}
    for line in text.splitlines():
        if line.startswith('RESULT '):
            for kv in line.split()[2:]:
                k, v = kv.split('=', 1)
                fig[k] = v
    m = re.search(r'runs (\d+) inc ([\d.]+) s, (\d+) inc ([\d.]+) s', text)
    dts = re.search(r'stable dt \(ccx\) (\S+) s, used dt (\S+) s', text)
    if not m or 'ns_per_element_increment' not in fig:
        log('  peer output not understood:\n' + text[-1500:])
        return None
    n1, t1, n2, t2 = int(m.group(1)), float(m.group(2)), int(m.group(3)), float(m.group(4))
    tets = int(fig['tets'])
    row = {'mesh': 'ccx %s' % mesh, 'tets': tets, 'ccx_ratio_pstrain': float(fig['ratio_pstrain']),
           'ccx_ratio_open': float(fig['ratio_open']),
           'ns_printed': float(fig['ns_per_element_increment']), 'n1': n1, 'n2': n2,
           't1': t1, 't2': t2, 'wall_s': time.time() - t0}
    # RESULTS.md fix-up: ccx picks its own increment (the stable dt, not 0.9 of it), so it takes
    # ~0.9 N increments while the script divides by N.
    row['ns_corrected'] = 1e9 * (t2 - t1) / (PEER_INC_FRACTION * (n2 - n1)) / tets
    if dts:
        row['ccx_stable_dt'] = float(dts.group(1).replace('D', 'E'))
    # Cross-check: the increments ccx took, from the increment it says it SELECTED and the step
    # period the script asked for (n x used dt); ccx 2.20 prints no per-increment lines.
    mesh_dir = os.path.join(rundir, 'calculix', 'tube_%s_t1' % mesh)
    counts = []
    for job, n in (('dyn_short', n1), ('dyn_long', n2)):
        try:
            sel = re.search(r'SELECTED time increment:\s*(\S+)',
                            open(os.path.join(mesh_dir, job + '.log')).read())
            counts.append(math.ceil(n * float(dts.group(2)) / float(sel.group(1).replace('D', 'E'))
                                    - 1e-6))
        except (OSError, AttributeError, ValueError):
            pass
    if len(counts) == 2 and counts[1] > counts[0] > 0:
        row['inc_counted'] = counts
        row['ns_counted'] = 1e9 * (t2 - t1) / (counts[1] - counts[0]) / tets
    # Nodes, from the script's mesh line.
    mn = re.search(r'nodes=(\d+) C3D4=(\d+)', text)
    if mn:
        row['nodes'] = int(mn.group(1))
    row['lame_s'] = None
    sm = re.search(r'static clamped .*wall ([\d.]+) s', text)
    sf = re.search(r'static axialfree.*wall ([\d.]+) s', text)
    if sm and sf:
        row['lame_s'] = (float(sm.group(1)), float(sf.group(1)))
    log('  %d tets: %.1f ns/elem-inc printed, %.1f corrected%s; Lame ratio clamped %.4f, free %.4f'
        % (tets, row['ns_printed'], row['ns_corrected'],
           (', %.1f from the increments ccx took %s' % (row['ns_counted'], counts))
           if 'ns_counted' in row else '', row['ccx_ratio_pstrain'], row['ccx_ratio_open']))
    return row


def fmt(x, spec):
    return '-' if x is None else format(x, spec)


NOISY = 1.25  # a figure whose repeats spread more than this (max / min) is marked *


def noisy(runs):
    return min(runs) <= 0 or max(runs) / min(runs) > NOISY


def cell(r, key):
    """A median ns figure, marked * when its repeats disagree (a loaded machine)."""
    v = r[key]
    return ('%.1f' % v) + ('*' if noisy(r[key + '_runs']) or v <= 0 else '')


def best_march(r, threads):
    vals = [r['march_ns_t%d' % th] for th in threads if r['march_ns_t%d' % th] > 0]
    return min(vals) if vals else None


def thesis_cols(r, threads):
    n = r.get('thesis_elements')
    if n not in THESIS_S_PER_STEP:
        return ['-', '-', '-']
    ns = 1e9 * THESIS_S_PER_STEP[n][0] / n
    ours = best_march(r, threads)
    return [format(n, ','), format(round(ns), ','), '-' if ours is None else '%.0f' % (ns / ours)]


def tables(rows, peers, pairs, info):
    t1, t2 = info['threads']
    out = []
    ap_s, ap_th = THESIS['apocrita']
    ar_s, ar_th = THESIS['archer']
    ap_ns = 1e9 * ap_s / THESIS['elements']
    ar_ns = 1e9 * ar_s / THESIS['elements']
    out.append('## Solid: cost per element-step and Lame accuracy, thick-walled tube '
               '(ri 0.2, ro 0.3, L 8 cm, linear, E 5 kPa, nu 0.35)')
    out.append('')
    out.append('Target: %.0f ns per element-step or better on one core. Thesis Table 4.1, mesh 1 '
               '(88,608 elements): %.0f s per step on %d threads (Apocrita) = %s ns per '
               'element-step wall, i.e. %s thread-ns (wall x threads); Archer %.0f s on %d threads '
               '= %s ns wall, %s thread-ns.'
               % (TARGET_NS, ap_s, ap_th, format(round(ap_ns), ','),
                  format(round(ap_ns * ap_th), ','), ar_s, ar_th, format(round(ar_ns), ','),
                  format(round(ar_ns * ar_th), ',')))
    out.append('')
    out.append('%s; %s. Cost: dynamic runs of %d steps on the largest meshes, up to %d on '
               'the smallest (the same ~13.6 M element-steps per run; the steps column: long/short), '
               'median of %d; internal forces = the solid\'s own timer (cost.ns_per_element_step); '
               'march = whole step, (wall(long) - wall(short)) / steps difference / elements; process = '
               'wall_seconds / steps / elements (set-up and output included). Lame: quasi-static '
               'at 1 Ba on %d threads, u_r(ro) at mid-length vs plane-strain (clamped) and '
               'open-ended (axially free) Lame; error = computed / exact - 1.'
               % (info['when'], info['load'], info['steps'], 2000, info['reps'],
                  info['lame_threads']))
    if info['busy']:
        out.append('')
        out.append('**The machine was busy** (other work used more than a quarter of a core on '
                   'average): it shared the cores, so the 2-thread figures (OpenMP threads wait '
                   'for each other every step) and the wall seconds are slowed; the 1-thread '
                   'medians hold best.')
    out.append('')
    head = ['tets', 'nodes', 'mesh a x t x l', 'steps', 'ns/elem-step 1 thr (int. forces)',
            '2 thr', 'speed-up (forces)', 'march ns 1 thr', 'march 2 thr', 'speed-up (march)',
            'process ns 1 thr', 'vs target', 'MB', 'Lame err clamped', 'Lame err free',
            'Lame solve s (clamped, free)', 'thesis mesh (tets)', 'thesis ns/elem-step wall (8 thr)',
            'thesis / ours (best march)']
    out.append('| ' + ' | '.join(head) + ' |')
    out.append('|' + '---|' * len(head))
    for r in rows:
        ok = 'ok' if r['if_ns_t%d' % t1] <= TARGET_NS else 'missed'
        okm = 'ok' if r['march_ns_t%d' % t1] <= TARGET_NS else 'missed'
        out.append('| ' + ' | '.join([
            format(r['tets'], ','), format(r['nodes'], ','),
            r['mesh'] + (' (%s)' % r['note'] if 'note' in r else ''),
            '%d/%d' % (r['steps'], r['short_steps']),
            cell(r, 'if_ns_t%d' % t1), cell(r, 'if_ns_t%d' % t2), '%.2f' % r['if_speedup'],
            cell(r, 'march_ns_t%d' % t1), cell(r, 'march_ns_t%d' % t2),
            '%.2f' % r['march_speedup'], '%.1f' % r['proc_ns_t%d' % t1],
            'forces %s, march %s' % (ok, okm), '%.1f' % r['mb'],
            '%+.2f%%' % (100 * r['err_clamped']), '%+.2f%%' % (100 * r['err_free']),
            '%.1f, %.1f' % (r['lame_s_clamped'], r['lame_s_free']),
        ] + thesis_cols(r, info['threads'])) + ' |')
    out.append('')
    out.append('* = the %d repeats spread more than %.2fx (max / min) or the difference came out '
               '<= 0: the machine was busy; quote the figure with care. Thesis columns: Table 4.1 '
               'seconds per solid step on Apocrita (8 threads) / the thesis mesh\'s elements, wall '
               'per element-step; "thesis / ours" divides it by our best march figure (1 or 2 '
               'threads here, 8 there: per thread-second the gap is wider still).'
               % (info['reps'], NOISY))
    if peers:
        out.append('')
        out.append('## Beside CalculiX 2.20 (tube_explicit.sh: gmsh unstructured C3D4, explicit, '
                   '1 thread; static Lame)')
        out.append('')
        out.append('CalculiX ns per element-increment: the script\'s difference of two runs, '
                   'corrected for the ~0.9 N increments ccx takes (RESULTS.md); ours: the march '
                   'figure (1 thread), the same kind of difference. Lame errors: ccx\'s static '
                   'ratio - 1 (mean u_r of outer nodes within 0.5 cm of mid-length, Po 2500 Ba, '
                   'linear so the ratio is load-free); ours at 1 Ba.')
        out.append('')
        head = ['code', 'tets', 'nodes', 'ns/elem-step (inc) 1 thr', 'printed by script',
                'RESULTS.md (Intel Xeon guest)', 'ours internal forces', 'Lame err clamped', 'Lame err free', 'ccx / ours (ns)']
        out.append('| ' + ' | '.join(head) + ' |')
        out.append('|' + '---|' * len(head))
        for p, r in pairs:
            out.append('| ' + ' | '.join([
                'CalculiX (%s)' % p['mesh'].split()[1], format(p['tets'], ','),
                format(p.get('nodes', 0), ','), '%.1f' % p['ns_corrected'],
                '%.1f' % p['ns_printed'], fmt(PEER_RECORDED.get(p['mesh'].split()[1]), '.0f'), '-',
                '%+.2f%%' % (100 * (p['ccx_ratio_pstrain'] - 1)),
                '%+.2f%%' % (100 * (p['ccx_ratio_open'] - 1)),
                '%.1f' % (p['ns_corrected'] / r['march_ns_t%d' % t1])]) + ' |')
            out.append('| ' + ' | '.join([
                'urosim %s' % r['mesh'], format(r['tets'], ','), format(r['nodes'], ','),
                cell(r, 'march_ns_t%d' % t1), '-', '-', cell(r, 'if_ns_t%d' % t1),
                '%+.2f%%' % (100 * r['err_clamped']), '%+.2f%%' % (100 * r['err_free']),
                '']) + ' |')
        notes = []
        for p, _ in pairs:
            if 'ns_counted' in p:
                notes.append('%s: %d and %d increments taken for %d and %d asked (from the '
                             'increment ccx SELECTED and the step period), %.1f ns'
                             % (p['mesh'], p['inc_counted'][0], p['inc_counted'][1], p['n1'],
                                p['n2'], p['ns_counted']))
        if notes:
            out.append('')
            out.append('Cross-check: ' + '; '.join(notes) + '.')
    return '\n'.join(out) + '\n'


def write_csv(path, rows, peers, t1, t2):
    fields = ['code', 'mesh', 'tets', 'nodes', 'dt_s', 'steps_long', 'steps_short',
              'ns_internal_forces_t1',
              'ns_internal_forces_t2', 'speedup_internal_forces', 'ns_march_t1', 'ns_march_t2',
              'speedup_march', 'ns_process_t1', 'ns_process_t2', 'peak_mb', 'lame_err_clamped',
              'lame_err_free', 'lame_s_clamped', 'lame_s_free', 'ns_per_increment_printed',
              'runs_ns_internal_forces_t1', 'runs_ns_internal_forces_t2', 'runs_ns_march_t1',
              'runs_ns_march_t2']
    with open(path, 'w', newline='') as f:
        w = csv.writer(f)
        w.writerow(fields)
        for r in rows:
            runs = lambda k: ' '.join('%.1f' % x for x in r[k])
            w.writerow(['urosim', r['mesh'], r['tets'], r['nodes'], '%.6g' % r['dt_s'],
                        r['steps'], r['short_steps'],
                        '%.2f' % r['if_ns_t%d' % t1], '%.2f' % r['if_ns_t%d' % t2],
                        '%.3f' % r['if_speedup'], '%.2f' % r['march_ns_t%d' % t1],
                        '%.2f' % r['march_ns_t%d' % t2], '%.3f' % r['march_speedup'],
                        '%.2f' % r['proc_ns_t%d' % t1], '%.2f' % r['proc_ns_t%d' % t2],
                        '%.1f' % r['mb'], '%.5f' % r['err_clamped'], '%.5f' % r['err_free'],
                        '%.2f' % r['lame_s_clamped'], '%.2f' % r['lame_s_free'], '',
                        runs('if_ns_t%d_runs' % t1), runs('if_ns_t%d_runs' % t2),
                        runs('march_ns_t%d_runs' % t1), runs('march_ns_t%d_runs' % t2)])
        for p in peers:
            ls = p.get('lame_s') or ('', '')
            w.writerow(['calculix', p['mesh'].split()[1], p['tets'], p.get('nodes', ''),
                        '%.6g' % p.get('ccx_stable_dt', float('nan')), p['n2'], p['n1'], '', '', '',
                        '%.2f' % p['ns_corrected'], '', '', '', '', '',
                        '%.5f' % (p['ccx_ratio_pstrain'] - 1), '%.5f' % (p['ccx_ratio_open'] - 1),
                        ls[0], ls[1], '%.2f' % p['ns_printed']])


def check_scene():
    s = yaml.safe_load(open(SCENE))
    m = s['solid']['mesh']
    num = lambda v: float(str(v).split()[0])
    mat = s['solid']['material']
    assert (num(m['inner_radius']), num(m['outer_radius']), num(m['length'])) == (RI, RO, LENGTH)
    assert str(mat['young']).split()[1] == 'kPa' and num(mat['young']) * 1e4 == E, mat
    assert num(mat['poisson']) == NU, mat
    eff = s['solid']['effects']
    assert 'fixed_nodes' in eff[0] and 'external_pressure' in eff[2], eff


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--build', required=True)
    ap.add_argument('--out', default=os.path.join(ROOT, 'out', 'bench'))
    ap.add_argument('--steps', type=int, default=400, help='steps of the long cost run')
    ap.add_argument('--reps', type=int, default=3)
    ap.add_argument('--meshes', default='', help='indices into the Table 4.1 list, e.g. 0,1')
    ap.add_argument('--quick', action='store_true', help='two small meshes, 1 rep, no peer')
    ap.add_argument('--no-peer', action='store_true')
    ap.add_argument('--peer-meshes', default='',
                    help='MESH:NINC,... for the peer (default coarse:1000,fine:500)')
    ap.add_argument('--peer-script', default=os.path.join(
        os.environ.get('UROSIM_PEERS_DIR', '/work/shared/peers'), 'calculix', 'tube_explicit.sh'))
    args = ap.parse_args()
    solid = os.path.join(os.path.abspath(args.build), 'solid', 'solid')
    if not os.access(solid, os.X_OK):
        sys.exit('solid_bench: %s not found; build it: cmake --build %s --target solid'
                 % (solid, args.build))
    check_scene()
    meshes = TABLE_4_1
    if args.quick:
        meshes, args.reps, args.no_peer, args.steps = TABLE_4_1[:2], 1, True, 100
    if args.meshes:
        meshes = [TABLE_4_1[int(i)] for i in args.meshes.split(',')]
    os.makedirs(args.out, exist_ok=True)
    work = os.path.join(args.out, 'solid_runs')
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    runner = Runner(solid, work)
    ncpu = os.cpu_count() or 1
    threads = [1, 2] if ncpu >= 2 else [1, 1]
    lame_threads = min(2, ncpu)
    log = lambda msg: print(msg, flush=True)
    load_before = loadavg()
    log('solid bench: %d meshes, load average %s, %d cpus' % (len(meshes), load_before, ncpu))
    t_start = time.time()
    others = OtherLoad()
    rows = []
    for thesis_n, m in meshes:
        rows.append(bench_mesh(runner, m, args.steps, args.reps, threads, lame_threads, log))
        rows[-1]['thesis_elements'] = thesis_n
    load_ours = loadavg()
    others_ours = others.cores()
    others_peer = OtherLoad()

    peers, pairs = [], []
    if not args.no_peer:
        if not os.path.exists(args.peer_script):
            log('CalculiX peer script %s not found: no peer figures' % args.peer_script)
        elif not shutil.which('ccx'):
            log('ccx not on PATH (Debian package calculix-ccx): no peer figures')
        else:
            rundir = os.path.join(args.out, 'peers')
            plist = PEER_MESHES
            if args.peer_meshes:
                plist = [(m.split(':')[0], int(m.split(':')[1])) for m in args.peer_meshes.split(',')]
            for mesh, ninc in plist:
                p = run_peer(args.peer_script, mesh, ninc, rundir, log)
                if p:
                    peers.append(p)
            # Ours on a structured mesh sized to each peer mesh's tet count.
            for p in peers:
                m = mesh_for(p['tets'])
                r = next((r for r in rows if r['mesh'] == '%dx%dx%d' % m), None)
                if r is None:
                    r = bench_mesh(runner, m, args.steps, args.reps, threads, lame_threads, log)
                    r['note'] = 'sized to CalculiX %s' % p['mesh'].split()[1]
                pairs.append((p, r))
    others_all, others_peer = others.cores(), others_peer.cores()
    busy = others_all > 0.25
    info = {'busy': busy, 'ncpu': ncpu, 'threads': threads, 'steps': args.steps, 'short': max(1, args.steps // 5),
            'reps': args.reps, 'lame_threads': lame_threads,
            'when': time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime(t_start)) +
                    ', %.0f min' % ((time.time() - t_start) / 60),
            'load': 'cpu %s; ' % cpu_model() + 'other work used %.2f of the %d cores on average during our Table 4.1 runs, '
                    '%.2f during the CalculiX part and %.2f over the whole bench (busy CPU time '
                    'from /proc/stat less this bench\'s own); load average (1, 5, 15 min) %s at '
                    'the start, %s after our runs, %s at the end'
                    % (others_ours, ncpu, others_peer, others_all, load_before, load_ours,
                       loadavg())}
    extra = [r for _, r in pairs if r not in rows]
    text = tables(rows + extra, peers, pairs, info)
    print()
    print(text)
    with open(os.path.join(args.out, 'solid.md'), 'w') as f:
        f.write(text)
    write_csv(os.path.join(args.out, 'solid.csv'), rows + extra, peers, threads[0], threads[-1])
    print('wrote %s and %s' % (os.path.join(args.out, 'solid.md'), os.path.join(args.out, 'solid.csv')))


if __name__ == '__main__':
    main()
