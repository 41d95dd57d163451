#!/usr/bin/python3
"""Fluid benchmark: what the fluid's accuracy costs, in four tables.

usage: fluid_bench.py --build BUILD [--out DIR] [--quick] [--reps N] [--no-peer]
                      [--sizes 64,128,192] [--ranks 1,2] [--peer-sizes 64,128]

1. cost of a step: the 3D lid-driven cavity (tests/bench/scenes/cavity3d.yaml) on N^3 cells x
   ranks x pressure method (pfmg_pcg, boomeramg_pcg): ns per cell-step without and within the
   pressure solve, pressure iterations, seconds per step, memory per cell net of a small-grid run,
   and the bandwidth the step's non-pressure part achieves against STREAM's triad;
2. beside OpenFOAM's icoFoam (../shared/peers/openfoam/cavity3d.sh) on the same cavity, grid,
   dt = 0.5 / N and number of steps: seconds per step, the ratio, and the centre-line u profiles'
   largest difference;
3. the thesis's Domain 4 grid (tests/bench/scenes/domain4.yaml, 19.5 M cells) on 2 ranks, and its
   reduced-domain variant (domain4_reduced.yaml) once the executable takes fluid.grid.blocks;
4. Taylor-Green (configs/taylor_green.yaml) at 16..128 cells a side with dt halved with h:
   error, observed order, seconds per step.

Writes DIR/fluid.md (the printed tables) and DIR/fluid.csv (one row per table line). Runs go to
DIR/fluid_runs/ (summaries kept, fields deleted). See tests/bench/README.md, "fluid".
"""
import argparse
import csv
import glob
import math
import os
import re
import shutil
import statistics
import subprocess
import sys
import threading
import time

import h5py
import numpy as np
import yaml

from solid_bench import OtherLoad, cpu_model, loadavg

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
SCENES = os.path.join(HERE, 'scenes')
CAVITY = os.path.join(SCENES, 'cavity3d.yaml')
DOMAIN4 = os.path.join(SCENES, 'domain4.yaml')
DOMAIN4_REDUCED = os.path.join(SCENES, 'domain4_reduced.yaml')
TAYLOR_GREEN = os.path.join(ROOT, 'configs', 'taylor_green.yaml')
PEERS = os.environ.get('UROSIM_PEERS_DIR', '/work/shared/peers')

NU = 0.01        # cm2/s, every scene here (mu 0.01 P, rho 1 g/cm3)
U_LID = 1.0      # cm/s, the cavity's lid
METHODS = ['pfmg_pcg', 'boomeramg_pcg']
BASELINE_N = 16  # the small grid whose memory stands for the fixed costs (libraries, MPI, hypre)

# Bytes the explicit step moves per cell, counted in fluid/navier_stokes.cpp (predict + project
# less the pressure solve; the boundary fills touch only the surface), as STREAM counts them: a
# read or a write of a double is 8 B, write-allocate not counted, each loop's arrays once.
#   predict: H for each component c reads u_x, u_y, u_z (into two planes)     9 R
#            AB2 update for each c reads p, H^(n-1)_c, u_c (H^n_c from the
#            planes) and writes u_c and H^(n-1)_c                            9 R + 6 W
#   project: right-hand side -rho div u* / (beta dt) reads u_x, u_y, u_z      3 R + 1 W
#            correction for each c reads p, u_c and writes u_c                 6 R + 3 W
# 27 reads + 10 writes = 37 doubles = 296 B per cell and step.
DOUBLES_PER_CELL_STEP = 37
# Arrays the explicit run keeps per cell (fluid/navier_stokes.hpp, main.cpp's SavedState, the
# solvers; as of commit 3b0b625), in doubles: H^(n-1) (3) and the Poisson right-hand side (hypre's
# b) without ghost layers; u (3) and p (hypre's x) with one; the blow-up guard's copy of u and p in
# single precision (4 floats = 2 doubles, ghosts included); BoomerAMG's b and x copies (2; PFMG-PCG
# works in the fields). H^n lives in two planes, the written fields are made a slab at a time.
# Everything else that grows with the grid is hypre's (matrix, Krylov vectors, multigrid levels).
OUR_PLAIN, OUR_GHOSTED, OUR_BOOMERAMG = 4, 6, 2
OUR_DOUBLES_PER_CELL = OUR_PLAIN + OUR_GHOSTED

# Earlier figures, printed beside this run's.
# ../shared/peers/RESULTS.md (2026-12-13, the same kind of KVM guest): icoFoam wall s/step on 2
# ranks (GAMG), and STREAM triad best GB/s, used when --no-peer skips the measurement.
PEER_RECORDED = {64: 0.3035, 128: 4.7519}
STREAM_RECORDED = {1: 15.23, 2: 28.77}
PEER_STEPS = {64: 20, 128: 10}  # as RESULTS.md ran them
RATIO_TARGET = 0.25             # ours / icoFoam seconds per step
# Ours beside icoFoam: the Helmholtz solves at icoFoam's U tolerance (1e-5; the pressure stays at
# its 1e-6), and two PFMG sweeps each way, the faster on this flow developing from rest (a third
# fewer iterations at 64^3; README, "Pressure").
PEER_SETS = ['fluid.viscous_solver.tolerance=1e-5', 'fluid.pressure_solver.relax_sweeps=2']
# Thesis Table 4.2, Domain 4: seconds per fluid step (processes); reduced domain L.1512-1514:
# Domain 5 went from 160 to 75 s per step with 213 of 413 blocks kept.
THESIS_D4 = {'apocrita': (150.0, 24), 'archer': (6.0, 32)}
D4_TARGET_S, D4_TARGET_BYTES = 3.0, 250.0
D4_DT = 1e-4  # s, the scenes' fluid_dt
D4_CELLS, D4_BLOCK = (64, 448, 680), (64, 64, 34)  # domain4.yaml, domain4_reduced.yaml


def log(msg):
    print(msg, flush=True)


def mib_to_bytes(mb):
    # peak_memory_mb is VmHWM in kB / 1024: MiB.
    return mb * 1048576.0


# ---------------------------------------------------------------------------------------------
# Running the fluid

class Fluid:
    """Runs build/fluid/fluid under mpirun and returns what the tables need from one run:
    the summary, per-step wall times from the progress lines and every rank's peak memory."""

    def __init__(self, build, workdir):
        self.exe = os.path.join(os.path.abspath(build), 'fluid', 'fluid')
        self.workdir, self.count = workdir, 0

    def run(self, scene, ranks, sets, tag, dt, keep_fields=False):
        """dt: the run's fixed step (s), to count the steps between progress lines."""
        self.count += 1
        out = os.path.join(self.workdir, '%03d_%s' % (self.count, tag))
        shutil.rmtree(out, ignore_errors=True)
        cmd = ['mpirun', '--oversubscribe'] + (['--allow-run-as-root'] if os.getuid() == 0 else [])
        cmd += ['-np', str(ranks), self.exe, scene, '--out', out]
        for s in sets:
            cmd += ['--set', s]
        p = subprocess.Popen(cmd, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, text=True, bufsize=1)
        lines = []  # (arrival time, line): the progress lines time the steps
        reader = threading.Thread(target=lambda: lines.extend((time.time(), l) for l in p.stdout))
        reader.start()
        peaks, ranks_of = {}, {}
        # The summary has rank 0's peak only; the others' come from /proc while they run
        # (VmHWM only grows, so the last sample is the nearest).
        while p.poll() is None:
            for rank, kb in self._rank_peaks(p.pid, ranks_of).items():
                peaks[rank] = max(peaks.get(rank, 0), kb)
            time.sleep(0.2)
        reader.join()
        path = os.path.join(out, 'summary.yaml')
        summary = yaml.safe_load(open(path)) if os.path.exists(path) else {}
        run = {'out': out, 'cmd': ' '.join(cmd), 'exit': p.returncode, 'summary': summary,
               'log': ''.join(l for _, l in lines)}
        if p.returncode == 0 and summary.get('status') == 'ok':
            mb0 = summary['peak_memory_mb']['fluid']
            polled = {r: kb / 1024.0 for r, kb in peaks.items()}
            run['rank_mb'] = [mb0] + [polled.get(r, mb0) for r in range(1, ranks)]
            run['rank_mb_polled'] = polled
            run['step_seconds'] = self._step_seconds(lines, dt)
            m = re.search(r'rank\(s\) \((\d+) x (\d+) x (\d+)\)', run['log'])
            run['dims'] = tuple(int(x) for x in m.groups()) if m else (ranks, 1, 1)
        if os.path.isdir(out):
            with open(os.path.join(out, 'run.log'), 'w') as f:
                f.write(run['cmd'] + '\n' + run['log'])
        if not keep_fields:
            self.drop_fields(out)
        return run

    @staticmethod
    def drop_fields(out):
        for f in ('fields.h5', 'fields.xdmf'):
            if os.path.exists(os.path.join(out, f)):
                os.remove(os.path.join(out, f))

    def _rank_peaks(self, launcher, ranks_of):
        """VmHWM (kB) by rank of the fluid processes mpirun started. Only mpirun's children are
        looked at, and each one's rank (OMPI_COMM_WORLD_RANK) is read once, so the poll costs
        next to nothing beside the run."""
        found = {}
        for children in glob.glob('/proc/%d/task/*/children' % launcher):
            try:
                pids = open(children).read().split()
            except OSError:
                continue
            for pid in pids:
                try:
                    if pid not in ranks_of:
                        argv = open('/proc/%s/cmdline' % pid, 'rb').read().split(b'\0')
                        env = open('/proc/%s/environ' % pid, 'rb').read().split(b'\0')
                        rank = [int(e.split(b'=')[1]) for e in env
                                if e.startswith(b'OMPI_COMM_WORLD_RANK=')]
                        ranks_of[pid] = rank[0] if rank and argv[0].decode() == self.exe else None
                    if ranks_of[pid] is None:
                        continue
                    for line in open('/proc/%s/status' % pid):
                        if line.startswith('VmHWM:'):
                            found[ranks_of[pid]] = int(line.split()[1])
                except (OSError, ValueError, UnicodeDecodeError):
                    pass
        return found

    @staticmethod
    def _step_seconds(lines, dt):
        """Wall seconds of each step after the first, from the arrival of the progress lines
        ('t: t = 0.0002 s / 0.0005 s (40%)'): the fluid prints one per tenth of time.end crossed,
        so with time.end = steps x dt each line closes one step or a few. The steps up to the
        first line (set-up, and the first, coldest step) are left out, as the peer script does."""
        marks = []
        for stamp, line in lines:
            m = re.search(r'\] t: t = (\S+) s / (\S+) s', line)
            if m:
                marks.append((stamp, float(m.group(1))))
        out = []
        for (s0, t0), (s1, t1) in zip(marks, marks[1:]):
            if t1 > t0:
                out.append((s1 - s0, t1 - t0))
        # Per step: each interval's seconds over the steps it holds (its time over dt).
        per = []
        for secs, span in out:
            n = max(1, round(span / dt))
            per += [secs / n] * n
        return per


def check(run, what):
    """A run that did not finish is a bench failure (exit 1), except where a caller handles it."""
    if run['exit'] != 0 or run['summary'].get('status') != 'ok':
        sys.exit('fluid_bench: %s failed (exit %d): %s\n%s\n%s'
                 % (what, run['exit'], run['cmd'], run['summary'].get('error'), run['log'][-2000:]))
    return run


def net_bytes_per_cell(run, base, cells):
    """Memory per cell with the small grid's (fixed costs) taken off, rank by rank."""
    total = sum(run['rank_mb']) - sum(base['rank_mb'])
    return mib_to_bytes(total) / cells


def our_bytes_per_cell(patch, method):
    """The fluid's own arrays per cell when each is stored in patches of `patch` cells (a rank's
    box, or a block of a reduced domain; the ghosted arrays carry one layer around each)."""
    ghosted = math.prod(n + 2 for n in patch) / math.prod(patch)
    extra = OUR_BOOMERAMG if method == 'boomeramg_pcg' else 0
    return 8 * (OUR_PLAIN + extra + OUR_GHOSTED * ghosted)


# ---------------------------------------------------------------------------------------------
# STREAM

def stream(enabled):
    """Triad GB/s by thread count: ../shared/peers/stream/stream.sh (3 x 320 MB arrays, best of 5,
    twice), the best of its two repeats. Falls back to RESULTS.md's figures."""
    if enabled:
        script = os.path.join(PEERS, 'stream', 'stream.sh')
        log('STREAM: %s 40000000 6' % script)
        p = subprocess.run(['bash', script, '40000000', '6'], stdout=subprocess.PIPE,
                           stderr=subprocess.PIPE, text=True,
                           env=dict(os.environ, PEERS_RUN_DIR='/tmp/peers-runs'))
        found = {}
        for m in re.finditer(r'threads=(\d+) triad_best_GBps=([\d.]+)', p.stdout):
            th, gb = int(m.group(1)), float(m.group(2))
            found[th] = max(found.get(th, 0.0), gb)
        if p.returncode == 0 and found:
            log('  triad best: ' + ', '.join('%d thread(s) %.2f GB/s' % kv for kv in sorted(found.items())))
            return found, 'measured now (stream.sh 40000000 6)'
        log('  STREAM failed (exit %d); using RESULTS.md\'s figures\n%s' % (p.returncode, p.stderr[-800:]))
    return dict(STREAM_RECORDED), 'RESULTS.md (not measured now)'


# ---------------------------------------------------------------------------------------------
# 1. The cost of a step

def cavity_steps(n):
    # ~10-20 steps on the large grids, more on small ones so start-up noise averages out.
    return max(10, min(40, round(15 * (128 / n) ** 3)))


def explicit_dt(n):
    # The explicit viscous step is held to h^2 / (12 nu) (AB2, three directions): this runs at
    # half of it, what fluid_dt: auto takes. The peer's 0.5 / N is 4 to 12 times larger here and
    # is refused; table 2 runs it with the Crank-Nicolson option.
    h = 1.0 / n
    return 0.5 * h * h / (12 * NU)


def cavity_sets(n, method, viscous, dt, steps):
    return ['fluid.grid.cells=[%d, %d, %d]' % (n, n, n), 'fluid.pressure_solver.method=' + method,
            'fluid.pressure_solver.tolerance=1e-6', 'fluid.viscous=' + viscous,
            'time.fluid_dt=%.12g' % dt, 'time.max_steps=%d' % steps,
            # time.end = the steps: one progress line per tenth, which times the steps.
            'time.end=%.12g' % (steps * dt)]


def table_cost(fluid, sizes, ranks_list, reps, triad):
    """Table 1: per grid, ranks and pressure method, the cost of the explicit step."""
    base = {}
    for r in ranks_list:
        for m in METHODS:
            base[(r, m)] = check(fluid.run(CAVITY, r, cavity_sets(BASELINE_N, m, 'explicit', 1e-4, 2),
                                           'base_%s_np%d' % (m, r), 1e-4), 'baseline')
    samples = {}
    for rep in range(reps):  # interleaved: a change of load hits every configuration alike
        for n in sizes:
            for r in ranks_list:
                for m in METHODS:
                    tag = 'cost_n%d_np%d_%s_r%d' % (n, r, m, rep)
                    run = check(fluid.run(CAVITY, r, cavity_sets(n, m, 'explicit', explicit_dt(n),
                                                                 cavity_steps(n)), tag,
                                          explicit_dt(n)), tag)
                    s = run['summary']
                    log('  %s: %.4f s/step, %.1f + %.1f ns/cell-step, %.1f iterations, %.0f MB'
                        % (tag, s['cost']['seconds_per_step'],
                           s['cost']['ns_per_cell_step_without_pressure'],
                           s['cost']['ns_per_cell_step_pressure'],
                           s['pressure_solver']['iterations_mean'], sum(run['rank_mb'])))
                    samples.setdefault((n, r, m), []).append(run)
    rows = []
    for n in sizes:
        for r in ranks_list:
            for m in METHODS:
                runs = samples[(n, r, m)]
                med = lambda f: statistics.median(f(x['summary']) for x in runs)
                cells = n ** 3
                sps = med(lambda s: s['cost']['seconds_per_step'])
                sp_pressure = med(lambda s: s['cost']['pressure_solve_seconds_per_step'])
                rest = med(lambda s: s['cost']['seconds_per_step']
                           - s['cost']['pressure_solve_seconds_per_step'])
                gbs = DOUBLES_PER_CELL_STEP * 8 * cells / rest * 1e-9
                bpc = statistics.median(net_bytes_per_cell(x, base[(r, m)], cells) for x in runs)
                rows.append({
                    'table': 'cost', 'N': n, 'cells': cells, 'ranks': r, 'method': m,
                    'steps': runs[0]['summary']['steps']['fluid'], 'dt_s': explicit_dt(n),
                    'ns_cell_step_without_pressure':
                        med(lambda s: s['cost']['ns_per_cell_step_without_pressure']),
                    'ns_cell_step_pressure': med(lambda s: s['cost']['ns_per_cell_step_pressure']),
                    'pressure_iterations_mean': med(lambda s: s['pressure_solver']['iterations_mean']),
                    'pressure_iterations_max': max(x['summary']['pressure_solver']['iterations_max']
                                                   for x in runs),
                    'solves_at_cap': max(x['summary']['pressure_solver']['solves_at_iteration_cap']
                                         for x in runs),
                    's_per_step': sps, 'pressure_s_per_step': sp_pressure,
                    'rest_s_per_step': rest, 'setup_s': med(lambda s: s['cost']['setup_seconds']),
                    'peak_mb_all_ranks': statistics.median(sum(x['rank_mb']) for x in runs),
                    'baseline_mb_all_ranks': sum(base[(r, m)]['rank_mb']),
                    'bytes_per_cell': bpc,
                    'our_bytes_per_cell': our_bytes_per_cell([n / d for d in runs[0]['dims']], m),
                    'achieved_GBps': gbs, 'stream_GBps': triad.get(r),
                    'stream_fraction': gbs / triad[r] if triad.get(r) else None,
                    'runs_s_per_step': [x['summary']['cost']['seconds_per_step'] for x in runs],
                })
    return rows


NOISY = 1.25  # repeats spreading more than this (max / min) are marked *: a loaded machine


def noisy(runs):
    return len(runs) > 1 and max(runs) / min(runs) > NOISY


def format_cost(rows, info):
    out = ['## 1. Cost of a step: 3D lid-driven cavity (Re 100), explicit viscous step',
           '',
           'Unit cube, lid y_hi at 1 cm/s, nu 0.01 cm2/s, no-slip elsewhere, from rest; dt = half '
           'the explicit viscous limit, h^2 / (24 nu) (the peer\'s 0.5 / N is refused by the '
           'explicit step); pressure tolerance 1e-6 (relative residual); %d to %d steps; medians of '
           '%d run(s). ns/cell-step: the fluid\'s own timers, per rank (wall x ranks / cells), step '
           'means including the first. B/cell: the peak memory of all ranks less that of a %d^3 run '
           '(same ranks and method), over the cells; "ours" counts the fluid\'s own arrays (%d doubles '
           'a cell, +2 with BoomerAMG; README) with their ghost layers, the rest is hypre (and '
           'allocator slack). GB/s: %d doubles '
           '= %d B per cell-step (fluid/navier_stokes.cpp, README) over the non-pressure seconds, '
           'against STREAM triad (%s) at as many threads as ranks.'
           % (min(r['steps'] for r in rows), max(r['steps'] for r in rows), info['reps'],
              BASELINE_N, OUR_DOUBLES_PER_CELL, DOUBLES_PER_CELL_STEP, DOUBLES_PER_CELL_STEP * 8,
              info['stream_source']),
           '']
    head = ['N^3', 'ranks', 'pressure', 'steps', 'dt s', 'ns/cell-step w/o pressure',
            'ns/cell-step pressure', 'p iters/solve (max)', 's/step', 'setup s', 'MB (all ranks)',
            'B/cell', 'ours B/cell', 'GB/s non-pressure', 'STREAM GB/s', '% of STREAM']
    out += ['| ' + ' | '.join(head) + ' |', '|' + '---|' * len(head)]
    for r in rows:
        cap = ' **%d at cap**' % r['solves_at_cap'] if r['solves_at_cap'] else ''
        out.append('| ' + ' | '.join([
            '%d^3' % r['N'], str(r['ranks']), r['method'], str(r['steps']), '%.3g' % r['dt_s'],
            '%.1f' % r['ns_cell_step_without_pressure'], '%.1f' % r['ns_cell_step_pressure'],
            '%.1f (%d)%s' % (r['pressure_iterations_mean'], r['pressure_iterations_max'], cap),
            '%.4f%s' % (r['s_per_step'], '*' if noisy(r['runs_s_per_step']) else ''),
            '%.2f' % r['setup_s'], '%.0f' % r['peak_mb_all_ranks'],
            '%.0f' % r['bytes_per_cell'], '%.0f' % r['our_bytes_per_cell'],
            '%.1f' % r['achieved_GBps'], '%.1f' % r['stream_GBps'] if r['stream_GBps'] else '-',
            '%.0f%%' % (100 * r['stream_fraction']) if r['stream_fraction'] else '-']) + ' |')
    if any(noisy(r['runs_s_per_step']) for r in rows):
        out += ['', '* = the %d repeats\' s/step spread more than %.2fx (max / min): other work '
                    'shared the cores; quote with care.' % (info['reps'], NOISY)]
    return out


# ---------------------------------------------------------------------------------------------
# 2. Beside OpenFOAM icoFoam

def centre_line(u, n):
    """u_x along the vertical centre line x = z = 0.5 from cell-centred (nz, ny, nx, 3) values:
    the line runs between cells N/2 - 1 and N/2 in x and z, so the four around it are averaged."""
    a = n // 2
    return u[a - 1:a + 1, :, a - 1:a + 1, 0].mean(axis=(0, 2))


def ours_last_velocity(out):
    with h5py.File(os.path.join(out, 'fields.h5'), 'r') as f:
        last = sorted(k for k in f.keys() if k.startswith('step_'))[-1]
        return f[last]['velocity'][...], float(f[last].attrs['time'][0])


def foam_velocity(case, n):
    """The last time directory's U (ascii, reconstructed) as (nz, ny, nx, 3): blockMesh numbers
    the cells of one simple-graded hex block x fastest, then y, then z."""
    times = [d for d in os.listdir(case) if re.fullmatch(r'[0-9.eE+-]+', d) and float(d) > 0]
    last = max(times, key=float)
    text = open(os.path.join(case, last, 'U')).read()
    head = re.search(r'internalField\s+nonuniform\s+List<vector>\s*(\d+)\s*\(', text)
    count = int(head.group(1))
    body = text[head.end():text.index('boundaryField', head.end())]
    values = np.array(body.replace('(', ' ').replace(')', ' ').replace(';', ' ').split()[:3 * count],
                      dtype=float)
    return values.reshape(n, n, n, 3), float(last)


def run_peer(n, steps, workdir, profile=True):
    """icoFoam through the peer script (its timing), then (profile) the same case again with the
    last step written (the script never writes fields). None when OpenFOAM is missing."""
    script = os.path.join(PEERS, 'openfoam', 'cavity3d.sh')
    rundir = os.path.join(workdir, 'peers')
    log('OpenFOAM peer: %s %d 2 %d (run dir %s)' % (script, n, steps, rundir))
    p = subprocess.run(['bash', script, str(n), '2', str(steps)], stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True, env=dict(os.environ, PEERS_RUN_DIR=rundir))
    m = re.search(r'RESULT openfoam_cavity3d .*wall_s_per_step=([\d.]+).*', p.stdout)
    if p.returncode != 0 or not m:
        log('  OpenFOAM peer skipped (exit %d):\n%s' % (p.returncode, p.stdout[-1000:]))
        return None
    iters = re.search(r'mean over steps 2..\d+ ([\d.]+)', p.stdout)
    peer = {'s_per_step': float(m.group(1)), 'p_iterations': float(iters.group(1)) if iters else None}
    log('  icoFoam %.4f s/step (%s p iterations per step)' % (peer['s_per_step'], peer['p_iterations']))
    if not profile:
        return peer
    case = os.path.join(rundir, 'openfoam', 'cavity3d_N%d_np2_GAMG_default' % n)
    copy = os.path.join(workdir, 'fluid_runs', 'openfoam_N%d_profile' % n)
    shutil.rmtree(copy, ignore_errors=True)
    shutil.copytree(case, copy)
    # Only the writing changes: the last step, in ascii.
    ctrl = os.path.join(copy, 'system', 'controlDict')
    text = open(ctrl).read()
    text = re.sub(r'writeInterval\s+\d+;', 'writeInterval   %d;' % steps, text)
    text = re.sub(r'writeFormat\s+\w+;', 'writeFormat     ascii;', text)
    open(ctrl, 'w').write(text)
    root = ['--allow-run-as-root'] if os.getuid() == 0 else []
    cmd = ('set +eu; source /usr/share/openfoam/etc/bashrc >/dev/null 2>&1; cd "%s" && '
           'mpirun %s --oversubscribe -np 2 icoFoam -parallel > log.profile 2>&1 && '
           'reconstructPar -latestTime > log.reconstruct 2>&1' % (copy, ' '.join(root)))
    q = subprocess.run(['bash', '-c', cmd])
    if q.returncode == 0:
        try:
            peer['u'], peer['time'] = foam_velocity(copy, n)
        except (OSError, ValueError, AttributeError) as e:
            log('  could not read the peer\'s U: %s' % e)
    else:
        log('  the peer\'s profile run failed (see %s/log.profile)' % copy)
    shutil.rmtree(copy, ignore_errors=True)  # hundreds of MB of ascii at 128^3
    return peer


def table_peer(fluid, sizes, reps, cost_rows, workdir, enabled):
    """Table 2: ours (Crank-Nicolson, dt = 0.5 / N, pfmg_pcg, 2 ranks) beside icoFoam."""
    rows = []
    if not enabled:
        return rows, 'skipped (--no-peer)'
    if not shutil.which('icoFoam') and not os.path.exists('/usr/share/openfoam/etc/bashrc'):
        # The peer script installs it itself when it can (apt-get): let it try.
        log('icoFoam not found: the peer script will try to install openfoam')
    for n in sizes:
        steps = PEER_STEPS.get(n, 10)
        dt = 0.5 / n
        # Peer and ours in turns, each pair in the same few seconds: this machine's speed drifts
        # by a third over minutes, so the ratio is the median of the pairs' ratios.
        runs, peers = [], []
        for rep in range(reps):
            peer = run_peer(n, steps, workdir, profile=rep == 0)
            if peer is None:
                return rows, 'skipped: OpenFOAM could not be installed or run (see the log above)'
            peers.append(peer)
            runs.append(check(fluid.run(CAVITY, 2, cavity_sets(n, 'pfmg_pcg', 'crank_nicolson', dt, steps)
                                        + PEER_SETS,
                                        'peer_n%d_r%d' % (n, rep), dt, keep_fields=rep == reps - 1),
                              'cavity beside the peer'))
        mine = [statistics.median(r['step_seconds']) for r in runs]
        ours = statistics.median(mine)
        ratio = statistics.median(a / b['s_per_step'] for a, b in zip(mine, peers))
        peer = dict(peers[0], s_per_step=statistics.median(b['s_per_step'] for b in peers))
        u, t_ours = ours_last_velocity(runs[-1]['out'])
        Fluid.drop_fields(runs[-1]['out'])
        row = {'table': 'peer', 'N': n, 'cells': n ** 3, 'ranks': 2, 'steps': steps, 'dt_s': dt,
               'ours_s_per_step': ours,
               'ours_pressure_iterations': runs[-1]['summary']['pressure_solver']['iterations_mean'],
               'ours_viscous_s_per_step':
                   statistics.median(r['summary']['cost']['viscous_solve_seconds_per_step'] for r in runs),
               'ours_pressure_s_per_step':
                   statistics.median(r['summary']['cost']['pressure_solve_seconds_per_step'] for r in runs),
               'peer_s_per_step': peer['s_per_step'], 'peer_p_iterations': peer['p_iterations'],
               'peer_recorded_s_per_step': PEER_RECORDED.get(n),
               'ratio': ratio, 'pair_ratios': [a / b['s_per_step'] for a, b in zip(mine, peers)]}
        # The explicit step of table 1 (2 ranks, pfmg) taken to the same simulated time.
        expl = next((r for r in cost_rows if r['N'] == n and r['ranks'] == 2
                     and r['method'] == 'pfmg_pcg'), None)
        row['explicit_s_per_peer_step'] = expl['s_per_step'] * dt / expl['dt_s'] if expl else None
        if 'u' in peer:
            a, b = centre_line(u, n), centre_line(peer['u'], n)
            diff = np.abs(a - b) / U_LID
            j = int(np.argmax(diff))
            row.update({'max_du_over_ulid': float(diff.max()), 'at_y_cm': (j + 0.5) / n,
                        'time_s': t_ours, 'peer_time_s': peer['time'],
                        'u_centre_ours': float(a[n // 2]), 'u_centre_peer': float(b[n // 2])})
        log('  ours %.4f s/step, ratio %.3f%s' % (ours, row['ratio'],
            ', max |du|/U %.4f' % row['max_du_over_ulid'] if 'max_du_over_ulid' in row else ''))
        rows.append(row)
    return rows, 'ran'


def format_peer(rows, status, reps):
    out = ['## 2. Beside OpenFOAM icoFoam (cavity3d.sh: PISO, GAMG, p tol 1e-6), 2 ranks', '']
    if not rows:
        return out + ['OpenFOAM peer ' + status + '.']
    out.append(
        'The same cavity, grid, dt = 0.5 / N (lid Courant 0.5) and number of steps. Ours: '
        'Crank-Nicolson viscous step (the explicit one is refused at this dt), pfmg_pcg with two '
        'sweeps each way, pressure tolerance 1e-6 relative (as icoFoam\'s p), Helmholtz 1e-5 (as '
        'its U); s/step = the median of the steps after the first '
        '(wall between progress lines; median of %d run(s)), as the peer script leaves out its '
        'first step. Peer and ours run in turns; the ratio is the median of the pairs\' ratios. "explicit" = table 1\'s explicit step (2 ranks, pfmg) times the steps it '
        'needs for one of these. Profile: u along x = z = 0.5 (the 4 cells around the line) '
        'after the last step; max |u_ours - u_icoFoam| / U_lid.' % reps)
    out.append('')
    head = ['N^3', 'steps', 'dt s', 'ours s/step', 'of it Helmholtz / pressure s', 'ours p iters',
            'icoFoam s/step', 'icoFoam RESULTS.md', 'ours / icoFoam (target < %.2f)' % RATIO_TARGET,
            'explicit s per dt', 'max |du| / U_lid (at y cm)', 'u(0.5) ours / icoFoam']
    out += ['| ' + ' | '.join(head) + ' |', '|' + '---|' * len(head)]
    for r in rows:
        ok = 'ok' if r['ratio'] < RATIO_TARGET else 'missed'
        out.append('| ' + ' | '.join([
            '%d^3' % r['N'], str(r['steps']), '%.5g' % r['dt_s'], '%.4f' % r['ours_s_per_step'],
            '%.4f / %.4f' % (r['ours_viscous_s_per_step'], r['ours_pressure_s_per_step']),
            '%.1f' % r['ours_pressure_iterations'], '%.4f' % r['peer_s_per_step'],
            '%.4f' % r['peer_recorded_s_per_step'] if r['peer_recorded_s_per_step'] else '-',
            '%.3f (%s; pairs %s)' % (r['ratio'], ok,
                                     ', '.join('%.3f' % x for x in r.get('pair_ratios', []))),
            '%.4f' % r['explicit_s_per_peer_step'] if r['explicit_s_per_peer_step'] else '-',
            '%.4f (%.3f)' % (r['max_du_over_ulid'], r['at_y_cm']) if 'max_du_over_ulid' in r else '-',
            '%.4f / %.4f' % (r['u_centre_ours'], r['u_centre_peer']) if 'u_centre_ours' in r else '-',
        ]) + ' |')
    out.append('')
    out.append('Helmholtz / pressure: the solver\'s timers, means over all steps (the first sets '
               'up the three Helmholtz solvers). icoFoam p iterations per step (2 PISO '
               'correctors): ' + ', '.join('%d^3 %.1f' % (r['N'], r['peer_p_iterations'])
                                          for r in rows if r['peer_p_iterations']) + '.')
    return out


# ---------------------------------------------------------------------------------------------
# 3. Domain 4

def table_domain4(fluid):
    """Table 3: the thesis's Domain 4 grid on 2 ranks, whole and reduced."""
    rows = []
    small = ['fluid.grid.cells=[16, 16, 16]', 'time.max_steps=2']
    base = check(fluid.run(DOMAIN4, 2, small, 'domain4_base', D4_DT), 'Domain 4 baseline')
    for scene, name in ((DOMAIN4, 'whole'), (DOMAIN4_REDUCED, 'reduced')):
        log('Domain 4 (%s): %s on 2 ranks' % (name, os.path.basename(scene)))
        run = fluid.run(scene, 2, [], 'domain4_' + name, D4_DT)
        if name == 'reduced' and run['exit'] == 2 and 'unknown key' in str(run['summary'].get('error')):
            log('  reduced domain: not built yet (%s)' % run['summary'].get('error'))
            rows.append({'table': 'domain4', 'variant': name, 'status': 'not built yet'})
            continue
        check(run, 'Domain 4 (%s)' % name)
        s = run['summary']
        cells = s['resolution']['fluid_cells']
        steps = s['steps']['fluid']
        per = run['step_seconds']
        row = {'table': 'domain4', 'variant': name, 'status': 'ok', 'cells': cells, 'ranks': 2,
               'box_cells': s['resolution'].get('fluid_box_cells', cells),
               'blocks': s['resolution'].get('fluid_blocks'),
               'steps': steps, 's_per_step': statistics.median(per) if per else None,
               # The first step from the timer's total less the others at the median.
               'first_step_s': s['cost']['seconds_per_step'] * steps
                               - (steps - 1) * statistics.median(per) if per else None,
               'timer_s_per_step': s['cost']['seconds_per_step'],
               'pressure_s_per_step': s['cost']['pressure_solve_seconds_per_step'],
               'predict_s_per_step': s['cost']['predict_seconds_per_step'],
               'correct_s_per_step': s['cost']['correct_seconds_per_step'],
               'pressure_iterations_mean': s['pressure_solver']['iterations_mean'],
               'pressure_iterations_max': s['pressure_solver']['iterations_max'],
               'solves_at_cap': s['pressure_solver']['solves_at_iteration_cap'],
               'setup_s': s['cost']['setup_seconds'], 'wall_s': s['wall_seconds'],
               'rank_mb': run['rank_mb'], 'baseline_mb': sum(base['rank_mb']),
               'bytes_per_cell': net_bytes_per_cell(run, base, cells),
               'our_bytes_per_cell': our_bytes_per_cell(
                   D4_BLOCK if 'fluid_blocks' in s['resolution'] else
                   [n / d for n, d in zip(D4_CELLS, run['dims'])], 'pfmg_pcg'),
               'dims': 'x'.join(map(str, run['dims'])),
               'max_velocity': s['results']['max_velocity']}
        log('  %.3f s/step after the first, %.0f B/cell, ranks %s MB'
            % (row['s_per_step'], row['bytes_per_cell'], ', '.join('%.0f' % m for m in run['rank_mb'])))
        rows.append(row)
    return rows


def format_domain4(rows):
    out = ['## 3. Thesis Domain 4: 64 x 448 x 680 cells (19.5 M), 0.5 x 4 x 22.5 cm, 2 ranks', '',
           '1 cmH2O at z_lo, 0 at z_hi, free slip on the sides, nu 0.01 cm2/s, dt 1e-4 s, explicit '
           'viscous, pfmg_pcg at 1e-6, from rest. s/step: median of the steps after the first '
           '(wall between progress lines); first step: set-up of the solve included (the fluid\'s '
           'timer). MB per rank: rank 0 from the summary, rank 1 its VmHWM read from /proc while it '
           'ran. B/cell = (both ranks\' peaks - a 16^3 run\'s) / cells. Targets: <= %.0f s per step, '
           '<= %.0f B per cell. Thesis (Table 4.2): %.0f s per step on %d Apocrita processes, %.0f s '
           'on %d Archer ones; reduced domain (Domain 5, 213 of 413 blocks): 160 -> 75 s.'
           % (D4_TARGET_S, D4_TARGET_BYTES, THESIS_D4['apocrita'][0], THESIS_D4['apocrita'][1],
              THESIS_D4['archer'][0], THESIS_D4['archer'][1]), '']
    head = ['variant', 'cells (of the box)', 'blocks kept', 'ranks (grid)', 'steps', 's/step', 'vs 3 s', 'first step s',
            'pressure / predict / correct s', 'p iters mean (max)', 'setup s', 'MB rank 0, 1',
            'B/cell', 'vs 250', 'ours B/cell', 'hypre + rest B/cell']
    out += ['| ' + ' | '.join(head) + ' |', '|' + '---|' * len(head)]
    for r in rows:
        if r['status'] != 'ok':
            out.append('| %s | reduced domain: %s |' % (r['variant'], r['status']) + ' |' * (len(head) - 2))
            continue
        cap = ' **%d at cap**' % r['solves_at_cap'] if r['solves_at_cap'] else ''
        out.append('| ' + ' | '.join([
            r['variant'], '%s (%.0f%%)' % (format(r['cells'], ','), 100 * r['cells'] / r['box_cells']),
            str(r['blocks']) if r['blocks'] else '-', '2 (%s)' % r['dims'], str(r['steps']),
            '%.3f' % r['s_per_step'], 'ok' if r['s_per_step'] <= D4_TARGET_S else 'missed',
            '%.2f' % r['first_step_s'],
            '%.3f / %.3f / %.3f' % (r['pressure_s_per_step'], r['predict_s_per_step'],
                                    r['correct_s_per_step']),
            '%.1f (%d)%s' % (r['pressure_iterations_mean'], r['pressure_iterations_max'], cap),
            '%.1f' % r['setup_s'], ', '.join('%.0f' % m for m in r['rank_mb']),
            '%.0f' % r['bytes_per_cell'],
            'ok' if r['bytes_per_cell'] <= D4_TARGET_BYTES else 'missed',
            '%.0f' % r['our_bytes_per_cell'], '%.0f' % (r['bytes_per_cell'] - r['our_bytes_per_cell']),
        ]) + ' |')
    out.append('')
    out.append('pressure / predict / correct: the fluid\'s timers, means over all steps (the '
               'first pressure solve starts from zero and takes most of the iterations).')
    ok = {r['variant']: r for r in rows if r['status'] == 'ok'}
    if 'whole' in ok and 'reduced' in ok:
        w, r = ok['whole'], ok['reduced']
        out.append('Reduced / whole: %.2f of the cells, %.2f of the time per step, %.2f of the '
                   'memory (thesis, Domain 5: 213 of 413 blocks, 75 / 160 s = 0.47).'
                   % (r['cells'] / w['cells'], r['s_per_step'] / w['s_per_step'],
                      (sum(r['rank_mb']) - r['baseline_mb']) / (sum(w['rank_mb']) - w['baseline_mb'])))
    return out


# ---------------------------------------------------------------------------------------------
# 4. Taylor-Green

def table_taylor_green(fluid, reps):
    """Table 4: the Taylor-Green vortex to t = 1 s, h and dt halved together."""
    rows = []
    for n in (16, 32, 64, 128):
        dt = 0.1 * 16 / n
        runs = [check(fluid.run(TAYLOR_GREEN, 1, ['fluid.grid.cells=[%d, %d, 2]' % (n, n),
                                                  'time.fluid_dt=%.12g' % dt],
                                'tg_n%d_r%d' % (n, rep), dt), 'Taylor-Green') for rep in range(reps)]
        s = runs[0]['summary']
        rows.append({'table': 'taylor_green', 'N': n, 'cells': 2 * n * n, 'dt_s': dt,
                     'steps': s['steps']['fluid'],
                     'velocity_relative_error': s['results']['velocity_relative_error'],
                     's_per_step': statistics.median(r['summary']['cost']['seconds_per_step'] for r in runs),
                     'ns_per_cell_step': statistics.median(r['summary']['cost']['ns_per_cell_step']
                                                           for r in runs),
                     'wall_s': statistics.median(r['summary']['wall_seconds'] for r in runs)})
    for a, b in zip(rows, rows[1:]):
        b['observed_order'] = math.log2(a['velocity_relative_error'] / b['velocity_relative_error'])
    return rows


def format_taylor_green(rows, reps):
    out = ['## 4. Taylor-Green vortex (configs/taylor_green.yaml): the cost of accuracy', '',
           'Periodic 2 pi box, U 1 cm/s, nu 0.01 cm2/s (Re 100), 2 cells in z, 1 rank, to t = 1 s '
           'with dt = 0.1 x 16 / N s (h and dt halved together); error = max |u - exact| / (U F(t)); '
           'order = log2 of the error ratio to the level before; s/step median of %d run(s).' % reps,
           '']
    head = ['N', 'cells', 'dt s', 'steps', 'velocity error', 'observed order', 's/step',
            'ns/cell-step', 'wall s (process)']
    out += ['| ' + ' | '.join(head) + ' |', '|' + '---|' * len(head)]
    for r in rows:
        out.append('| ' + ' | '.join([
            str(r['N']), format(r['cells'], ','), '%.5g' % r['dt_s'], str(r['steps']),
            '%.3e' % r['velocity_relative_error'],
            '%.2f' % r['observed_order'] if 'observed_order' in r else '-',
            '%.5f' % r['s_per_step'], '%.0f' % r['ns_per_cell_step'], '%.2f' % r['wall_s']]) + ' |')
    return out


# ---------------------------------------------------------------------------------------------

def write_csv(path, rows):
    fields = []
    for r in rows:
        fields += [k for k in r if k not in fields]
    with open(path, 'w', newline='') as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        for r in rows:
            w.writerow({k: (' '.join('%.6g' % x for x in v) if isinstance(v, list) else
                            '%.6g' % v if isinstance(v, float) else v) for k, v in r.items()})


def build_info(exe):
    try:
        rev = subprocess.run(['git', '-C', ROOT, 'rev-parse', '--short', 'HEAD'], text=True,
                             stdout=subprocess.PIPE, stderr=subprocess.DEVNULL).stdout.strip()
        dirty = subprocess.run(['git', '-C', ROOT, 'status', '--porcelain', 'fluid', 'common'],
                               text=True, stdout=subprocess.PIPE).stdout.strip()
    except OSError:
        rev, dirty = 'unknown', ''
    built = time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime(os.path.getmtime(exe)))
    return 'commit %s%s, fluid built %s' % (rev, ' (fluid/ or common/ modified)' if dirty else '', built)


def prepare_runs(build, out, name):
    """The fluid executable (exits naming the build command when missing), a fresh
    OUT/<name>_runs/ and the runner writing there."""
    exe = os.path.join(os.path.abspath(build), 'fluid', 'fluid')
    if not os.access(exe, os.X_OK):
        sys.exit('%s_bench: %s not found; build it: cmake --build %s --target fluid'
                 % (name, exe, build))
    os.makedirs(out, exist_ok=True)
    work = os.path.join(out, name + '_runs')
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    return Fluid(build, work), exe


def run_warnings(exe, built_at_start, busy, slowed):
    """The header's warnings: the executable rebuilt during the bench, other work on the cores
    (`slowed`: what it slows)."""
    lines = []
    if os.path.getmtime(exe) != built_at_start:
        lines += ['', '**The fluid executable was rebuilt while the bench ran**: the rows may '
                      'come from different builds.']
    if busy > 0.25:
        lines += ['', '**The machine was busy**: %s.' % slowed]
    return lines


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--build', required=True)
    ap.add_argument('--out', default=os.path.join(ROOT, 'out', 'bench'))
    ap.add_argument('--quick', action='store_true',
                    help='64^3 and 128^3 only, 1 repeat, the peer at 64^3 only')
    ap.add_argument('--reps', type=int, default=None, help='repeats per configuration (3; quick 1)')
    ap.add_argument('--no-peer', action='store_true', help='neither STREAM nor OpenFOAM')
    ap.add_argument('--sizes', default=None, help='cells per side for table 1 (64,128,192)')
    ap.add_argument('--ranks', default='1,2', help='ranks for table 1')
    ap.add_argument('--peer-sizes', default=None, help='grids beside icoFoam (64,128; quick 64)')
    ap.add_argument('--tables', default='1,2,3,4', help='which tables to run (1,2,3,4)')
    args = ap.parse_args()
    reps = args.reps or (1 if args.quick else 3)
    sizes = [int(x) for x in (args.sizes or ('64,128' if args.quick else '64,128,192')).split(',')]
    ranks = [int(x) for x in args.ranks.split(',')]
    peer_sizes = [int(x) for x in (args.peer_sizes or ('64' if args.quick else '64,128')).split(',')]

    fluid, fluid_exe = prepare_runs(args.build, args.out, 'fluid')
    built_at_start = os.path.getmtime(fluid_exe)

    t_start = time.time()
    load_start = loadavg()
    others = OtherLoad()
    log('fluid bench: sizes %s, ranks %s, %d repeat(s), peer %s; load average %s'
        % (sizes, ranks, reps, 'off' if args.no_peer else peer_sizes, load_start))
    tables = {int(x) for x in args.tables.split(',')}
    triad, stream_source = stream(not args.no_peer and 1 in tables)
    info = {'reps': reps, 'stream_source': stream_source}
    timings = {}

    tables = {int(x) for x in args.tables.split(',')}

    def timed(name, number, table, empty):
        if number not in tables:
            timings[name] = 0.0
            return empty
        t0 = time.time()
        result = table()
        timings[name] = time.time() - t0
        return result

    cost = timed('cost', 1, lambda: table_cost(fluid, sizes, ranks, reps, triad), [])
    peer, peer_status = timed('peer', 2, lambda: table_peer(fluid, peer_sizes, reps, cost, args.out,
                                                            not args.no_peer), ([], 'not run'))
    domain4 = timed('domain4', 3, lambda: table_domain4(fluid), [])
    tg = timed('taylor_green', 4, lambda: table_taylor_green(fluid, reps), [])

    busy = others.cores()
    header = ['# Fluid benchmark', '',
              '%s; %s, %d cpus; %s. Took %.1f min (cost %.1f, peer %.1f, Domain 4 %.1f, '
              'Taylor-Green %.1f). Other work used %.2f of the cores on average (busy CPU time '
              'from /proc/stat less this bench\'s own); load average (1, 5, 15 min) %s at the start, '
              '%s at the end.'
              % (time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime(t_start)), cpu_model(),
                 os.cpu_count() or 1, build_info(fluid_exe), (time.time() - t_start) / 60,
                 timings['cost'] / 60, timings['peer'] / 60, timings['domain4'] / 60,
                 timings['taylor_green'] / 60, busy, load_start, loadavg())]
    header += run_warnings(fluid_exe, built_at_start, busy,
                           'the 2-rank figures and the wall seconds are slowed by the other work '
                           'sharing the cores')
    lines = header
    if cost:
        lines += [''] + format_cost(cost, info)
    if 2 in tables:
        lines += [''] + format_peer(peer, peer_status, reps)
    if domain4:
        lines += [''] + format_domain4(domain4)
    if tg:
        lines += [''] + format_taylor_green(tg, reps)
    text = '\n'.join(lines) + '\n'
    print()
    print(text)
    with open(os.path.join(args.out, 'fluid.md'), 'w') as f:
        f.write(text)
    write_csv(os.path.join(args.out, 'fluid.csv'), cost + peer + domain4 + tg)
    log('wrote %s and %s' % (os.path.join(args.out, 'fluid.md'), os.path.join(args.out, 'fluid.csv')))


if __name__ == '__main__':
    main()
