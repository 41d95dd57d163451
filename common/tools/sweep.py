#!/usr/bin/python3
"""urosim sweeps and refinement studies: `./run sweep SWEEP.yaml` (docs/sweeps.md).

A sweep runs one base scene many times with different `--set` overrides, one out dir per case, and
tabulates the results every run leaves in its summary.yaml (ARCHITECTURE.md) into sweep.csv. A
study is a sweep whose cases are refinement levels (coarse -> fine); it adds study.csv (observed
order, Richardson extrapolation, GCI, error and cost per level) and study.png (error against wall
time). The arithmetic is in study_math.py; this file is reading, running and writing.

Sample runs:
  ./run sweep SWEEP.yaml                                         # cases run with ./run
  /usr/bin/python3 common/tools/sweep.py --root . --build build SWEEP.yaml --out /tmp/s --parallel 2
  ... --runner "/usr/bin/python3 tests/unit/tools/fake_run.py"   # no simulator needed
  ... --dry-run                                                  # print the case commands only

Exit status: 0 all cases ok; 1 a case failed (its row says why); 2 a bad sweep file or option
(a one-line error naming the key, like the rest of urosim).
"""

import argparse
import csv
import difflib
import itertools
import math
import os
import re
import shlex
import shutil
import signal
import subprocess
import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Dict, List, Optional

import yaml

sys.path.insert(0, str(Path(__file__).resolve().parent))
import study_math  # noqa: E402  (next to this file; not an installed package)

TOP_KEYS = ["sweep", "description", "base", "set", "cases", "product", "study", "results",
            "parallel", "run_args", "timeout"]
STUDY_KEYS = ["key", "keys", "levels", "ratio", "ratio_key", "size_is", "dimensions", "exact",
              "safety_factor"]


class SweepError(Exception):
    """A bad sweep file or option: exit status 2, one line naming the key and what is accepted."""


# ---------------------------------------------------------------------------------------------
# The sweep file
# ---------------------------------------------------------------------------------------------

@dataclass
class Study:
    """A refinement study: which keys are refined, their values per level, and the ratios."""
    keys: List[str]
    levels: List[List[Any]]          # levels[k][i] is the value of keys[i] at level k
    ratios: List[float]              # r between level k and k+1
    ratio_note: str                  # how the ratios were obtained, for the printed report
    exact: Dict[str, float]
    safety_factor: float


@dataclass
class Sweep:
    """A checked sweep file: everything needed to build and run the cases."""
    name: str
    file: Path
    base: Path
    common: Dict[str, Any]           # `set`: overrides for every case
    cases: List[Dict[str, Any]]      # per-case overrides (those that vary), in case order
    results: Optional[List[str]]     # None: every result the summaries report
    parallel: int
    run_args: List[str]
    timeout: Optional[float]
    study: Optional[Study] = None


def did_you_mean(word: str, accepted: List[str]) -> str:
    """A "did you mean" hint when a close candidate exists: typos in keys are the usual error."""
    close = difflib.get_close_matches(word, accepted, n=1, cutoff=0.6)
    return f"did you mean '{close[0]}'? " if close else ""


def check_keys(node: Dict, accepted: List[str], path: str) -> None:
    """Rejects unknown keys, naming the key and listing the accepted ones (STYLE rule 9)."""
    for key in node:
        if key not in accepted:
            where = f"{path}.{key}" if path else str(key)
            raise SweepError(f"{where}: unknown key; {did_you_mean(str(key), accepted)}"
                             f"accepted: {', '.join(accepted)}")


def check_override_map(node: Any, path: str) -> Dict[str, Any]:
    """A map of scene key paths to values, as `--set key.path=value` will receive them."""
    if node is None:
        return {}
    if not isinstance(node, dict):
        raise SweepError(f"{path}: expected a map of scene key paths to values, e.g. "
                         f"{{solid.mesh.around: 24}}")
    for key in node:
        if not isinstance(key, str) or not key or "=" in key or " " in key:
            raise SweepError(f"{path}: '{key}' — a scene key path like solid.mesh.around expected")
    return dict(node)


def load_sweep(file: Path) -> Sweep:
    """Reads and checks a sweep file; every error is a SweepError naming the key."""
    if not file.is_file():
        raise SweepError(f"sweep file '{file}' not found")
    try:
        doc = yaml.safe_load(file.read_text())
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = f" line {mark.line + 1}" if mark else ""
        raise SweepError(f"{file}{where}: YAML syntax error: {getattr(e, 'problem', e)}")
    if not isinstance(doc, dict):
        raise SweepError(f"{file}: expected a map with keys {', '.join(TOP_KEYS)}")
    check_keys(doc, TOP_KEYS, "")

    name = doc.get("sweep", file.stem)
    if not isinstance(name, str) or not re.fullmatch(r"[A-Za-z0-9_.\-]+", name):
        raise SweepError(f"sweep: '{name}' — a name of letters, digits, _ . - expected "
                         f"(it names the out dir)")
    if "base" not in doc:
        raise SweepError("base: missing; the base scene, relative to the sweep file")
    base = (file.parent / str(doc["base"])).resolve()
    if not base.is_file():
        raise SweepError(f"base: '{doc['base']}' — scene not found (looked for {base})")

    common = check_override_map(doc.get("set"), "set")
    sweep = Sweep(name=name, file=file, base=base, common=common, cases=[],
                  results=parse_results(doc.get("results")),
                  parallel=parse_positive_int(doc.get("parallel", 1), "parallel"),
                  run_args=parse_run_args(doc.get("run_args")),
                  timeout=parse_timeout(doc.get("timeout")))

    given = [k for k in ("cases", "product", "study") if k in doc]
    if len(given) != 1:
        raise SweepError(f"{', '.join(given) if given else 'cases'}: "
                         f"{'give exactly one of' if given else 'missing; give one of'} "
                         f"cases (a list of override maps), product (lists to combine), "
                         f"study (refinement levels)")
    if "cases" in doc:
        sweep.cases = parse_cases(doc["cases"])
    elif "product" in doc:
        sweep.cases = parse_product(doc["product"])
    else:
        sweep.study = parse_study(doc["study"])
        sweep.cases = [dict(zip(sweep.study.keys, level)) for level in sweep.study.levels]
    return sweep


def parse_results(node: Any) -> Optional[List[str]]:
    """`results`: the summary.yaml result names to tabulate; absent means all of them."""
    if node is None:
        return None
    names = [node] if isinstance(node, str) else node
    if not isinstance(names, list) or not names or not all(isinstance(n, str) for n in names):
        raise SweepError(f"results: '{node}' — a list of result names from summary.yaml expected")
    return names


def parse_positive_int(node: Any, path: str) -> int:
    if isinstance(node, bool) or not isinstance(node, int) or node < 1:
        raise SweepError(f"{path}: '{node}' — an integer >= 1 expected")
    return node


def parse_run_args(node: Any) -> List[str]:
    """`run_args`: extra ./run options for every case, e.g. [--np-fluid, 4]."""
    if node is None:
        return []
    if not isinstance(node, list) or any(isinstance(a, (dict, list)) for a in node):
        raise SweepError(f"run_args: '{node}' — a list of ./run options expected, "
                         f"e.g. [--np-fluid, 4, --np-solid, 1]")
    return [str(a) for a in node]


def parse_timeout(node: Any) -> Optional[float]:
    """`timeout`: seconds a case may take ("90 min", "2 h" and "600 s" also accepted)."""
    if node is None:
        return None
    units = {"s": 1.0, "min": 60.0, "h": 3600.0}
    number, unit = split_quantity(node)
    if number is None or number <= 0 or (unit or "s") not in units:
        raise SweepError(f"timeout: '{node}' — a positive time expected; accepted units: s, min, h")
    return number * units[unit or "s"]


def parse_cases(node: Any) -> List[Dict[str, Any]]:
    if not isinstance(node, list) or not node:
        raise SweepError("cases: expected a non-empty list of override maps, "
                         "e.g. [{solid.mesh.around: 16}, {solid.mesh.around: 24}]")
    return [check_override_map(c, f"cases.{i}") for i, c in enumerate(node)]


def parse_product(node: Any) -> List[Dict[str, Any]]:
    """The cartesian product of the lists, the first key varying slowest (like nested loops)."""
    product = check_override_map(node, "product")
    if not product:
        raise SweepError("product: empty; give each key a list of values")
    for key, values in product.items():
        if not isinstance(values, list) or not values:
            raise SweepError(f"product.{key}: '{values}' — a non-empty list of values expected")
    keys = list(product)
    return [dict(zip(keys, combo)) for combo in itertools.product(*product.values())]


def parse_study(node: Any) -> Study:
    """`study`: refined keys, levels coarse -> fine, ratios, optional exact values."""
    if not isinstance(node, dict):
        raise SweepError("study: expected a map with key (or keys), levels, ratio, size_is, exact")
    check_keys(node, STUDY_KEYS, "study")
    if ("key" in node) == ("keys" in node):
        raise SweepError("study: give key (one refined scene key) or keys (several refined "
                         "together), not both and not neither")
    keys = [node["key"]] if "key" in node else node["keys"]
    if not isinstance(keys, list) or not keys or not all(isinstance(k, str) and k for k in keys) \
            or len(set(keys)) != len(keys):
        raise SweepError(f"study.{'key' if 'key' in node else 'keys'}: '{keys}' — "
                         f"scene key paths expected (distinct)")
    check_override_map({k: None for k in keys}, "study.keys")

    levels = node.get("levels")
    if not isinstance(levels, list):
        raise SweepError("study.levels: missing; a list of values, coarse -> fine")
    if len(levels) < 3:
        raise SweepError(f"study.levels: {len(levels)} levels; an observed order needs at least 3")
    if "keys" in node:
        for k, level in enumerate(levels):
            if not isinstance(level, list) or len(level) != len(keys):
                raise SweepError(f"study.levels.{k}: '{level}' — a list of {len(keys)} values "
                                 f"(one per key: {', '.join(keys)}) expected")
    else:
        levels = [[v] for v in levels]

    ratio_key = node.get("ratio_key", keys[0])
    if ratio_key not in keys:
        raise SweepError(f"study.ratio_key: '{ratio_key}' — one of the study keys expected; "
                         f"accepted: {', '.join(keys)}")
    ratio_values = [level[keys.index(ratio_key)] for level in levels]
    ratios, note = parse_ratio(node, ratio_key, ratio_values)

    exact = node.get("exact") or {}
    if not isinstance(exact, dict):
        raise SweepError("study.exact: expected a map of result names to exact values")
    for name, value in exact.items():
        number, unit = split_quantity(value)
        if number is None or unit:
            raise SweepError(f"study.exact.{name}: '{value}' — a number expected "
                             f"(results are CGS numbers, no unit)")
        exact[name] = number

    fs = node.get("safety_factor", study_math.SAFETY_FACTOR)
    if isinstance(fs, bool) or not isinstance(fs, (int, float)) or fs <= 0:
        raise SweepError(f"study.safety_factor: '{fs}' — a positive number expected (Roache: 1.25)")
    return Study(keys=keys, levels=levels, ratios=ratios, ratio_note=note, exact=exact,
                 safety_factor=float(fs))


def parse_ratio(node: Dict, ratio_key: str, values: List[Any]):
    """The ratio per level pair: a number, a list, or auto from the level values.

    auto reads the numbers of `ratio_key` (in one unit), takes them as counts or sizes (size_is,
    inferred as count when every value is an integer), and insists that each r > 1, because a
    study listed fine -> coarse would give orders of the wrong sign without any other symptom.
    """
    ratio = node.get("ratio", "auto")
    n_pairs = len(values) - 1
    for key in ("size_is", "dimensions"):
        if key in node and ratio != "auto":
            raise SweepError(f"study.{key}: only used with ratio: auto (ratio is {ratio})")
    if isinstance(ratio, (int, float)) and not isinstance(ratio, bool):
        ratio = [ratio] * n_pairs
    if isinstance(ratio, list):
        if len(ratio) != n_pairs or not all(isinstance(r, (int, float)) and not isinstance(r, bool)
                                            and r > 1 for r in ratio):
            raise SweepError(f"study.ratio: '{node.get('ratio')}' — auto, a number > 1, or a "
                             f"list of {n_pairs} numbers > 1 (one per level pair)")
        return [float(r) for r in ratio], "given"
    if ratio != "auto":
        raise SweepError(f"study.ratio: '{ratio}' — accepted: auto, a number > 1, a list of numbers")

    parsed = [split_quantity(v) for v in values]
    units = {u for _, u in parsed}
    if any(n is None for n, _ in parsed) or len(units) != 1:
        raise SweepError(f"study.ratio: auto needs the levels of {ratio_key} as numbers in one "
                         f"unit (got {values}); or give ratio: a number")
    numbers = [n for n, _ in parsed]
    size_is = node.get("size_is")
    inferred = size_is is None
    if inferred:
        size_is = "count" if all(float(n).is_integer() for n in numbers) else "size"
    if size_is not in ("count", "size"):
        raise SweepError(f"study.size_is: '{size_is}' — accepted: count, size")
    dimensions = node.get("dimensions", 1)
    if isinstance(dimensions, bool) or not isinstance(dimensions, int) or dimensions < 1:
        raise SweepError(f"study.dimensions: '{dimensions}' — an integer >= 1 expected")
    try:
        ratios = study_math.refinement_ratios(numbers, size_is, dimensions)
    except ValueError as e:
        raise SweepError(f"study.levels: {e}")
    for k, r in enumerate(ratios):
        if not r > 1:
            raise SweepError(f"study.levels: r = {r:.4g} between levels {k} and {k + 1} "
                             f"({values[k]} -> {values[k + 1]}) as a {size_is}; list levels "
                             f"coarse -> fine{', or set size_is' if inferred else ''}")
    how = f"{size_is} (inferred)" if inferred else size_is
    dims = f", {dimensions}-D" if dimensions > 1 else ""
    return ratios, f"auto from {ratio_key} as a {how}{dims}"


def split_quantity(value: Any):
    """(number, unit) from 24, 1.5, "1e-4 s", "2500 Ba"; (None, None) when not a quantity.

    PyYAML reads 1e-4 (no dot) as a string, so numbers inside strings count as numbers.
    """
    if isinstance(value, bool):
        return None, None
    if isinstance(value, (int, float)):
        return float(value), ""
    match = re.fullmatch(r"\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(\S*)\s*", str(value))
    if not match:
        return None, None
    return float(match.group(1)), match.group(2)


# ---------------------------------------------------------------------------------------------
# Running the cases
# ---------------------------------------------------------------------------------------------

@dataclass
class CaseResult:
    """One row of sweep.csv: what the case's summary.yaml (or its absence) says."""
    status: str = "failed"
    error: Optional[str] = None
    wall_seconds: Optional[float] = None
    peak_memory_mb: Optional[float] = None
    results: Dict[str, Any] = field(default_factory=dict)


def format_value(value: Any) -> str:
    """A YAML value as the text after `--set key=`, which the scene reader parses as YAML.

    Scalars are written as the user wrote them (2500 Ba, 1e-4 s) rather than re-dumped by PyYAML,
    which would quote "1e-4" into a string; lists and maps become flow YAML.
    """
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return repr(value)
    if isinstance(value, list):
        return "[" + ", ".join(format_value(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k}: {format_value(v)}" for k, v in value.items()) + "}"
    text = str(value)
    plain = text and text == text.strip() and not re.search(r"[:#,\[\]{}&*!|>'\"%@`]", text)
    return text if plain else "'" + text.replace("'", "''") + "'"


def case_command(runner: List[str], base: Path, out_dir: Path, overrides: Dict[str, Any],
                 run_args: List[str]) -> List[str]:
    """RUNNER BASE --out DIR --set k=v ... RUN_ARGS: the ./run scene command line."""
    cmd = list(runner) + [str(base), "--out", str(out_dir)]
    for key, value in overrides.items():
        cmd += ["--set", f"{key}={format_value(value)}"]
    return cmd + run_args


def peak_memory_total(node: Any) -> Optional[float]:
    """peak_memory_mb as one number: a scalar, or the sum over the sides ({fluid: .., solid: ..})."""
    if isinstance(node, dict):
        values = [v for v in node.values() if isinstance(v, (int, float)) and not isinstance(v, bool)]
        return float(sum(values)) if values else None
    if isinstance(node, (int, float)) and not isinstance(node, bool):
        return float(node)
    return None


def read_summary(path: Path) -> CaseResult:
    """The case's summary.yaml as a CaseResult; a missing or unreadable one is a failure."""
    try:
        doc = yaml.safe_load(path.read_text())
    except (OSError, yaml.YAMLError) as e:
        return CaseResult(error=f"summary.yaml unreadable: {one_line(str(e))}")
    if not isinstance(doc, dict):
        return CaseResult(error="summary.yaml is not a map")
    wall = doc.get("wall_seconds")
    results = doc.get("results") or {}
    return CaseResult(
        status="ok" if doc.get("status") == "ok" else "failed",
        error=None if doc.get("error") is None else one_line(str(doc["error"])),
        wall_seconds=float(wall) if isinstance(wall, (int, float)) else None,
        peak_memory_mb=peak_memory_total(doc.get("peak_memory_mb")),
        results=results if isinstance(results, dict) else {})


def one_line(text: str) -> str:
    return " ".join(text.split())


def last_log_line(log: Path) -> str:
    """The last non-empty line of a case log: where ./run and the executables say what went wrong."""
    try:
        lines = [line.strip() for line in log.read_text(errors="replace").splitlines()]
    except OSError:
        return ""
    lines = [line for line in lines if line]
    return lines[-1] if lines else ""


class Runner:
    """Runs case commands, one process group each, so that a timeout or Ctrl-C can stop a case
    together with whatever it started (mpirun and its ranks), and nothing else."""

    def __init__(self, env: Dict[str, str], timeout: Optional[float]):
        self.env = env
        self.timeout = timeout
        self.running = set()
        self.lock = threading.Lock()

    def run(self, cmd: List[str], out_dir: Path) -> CaseResult:
        out_dir.mkdir(parents=True, exist_ok=True)
        summary = out_dir / "summary.yaml"
        if summary.exists():
            summary.unlink()  # a stale summary from an earlier sweep must not pass for this run
        log = out_dir / "log.txt"
        (out_dir / "case.yaml").write_text(yaml.safe_dump({"command": cmd}, sort_keys=False))
        with open(log, "w") as log_file:
            try:
                proc = subprocess.Popen(cmd, stdout=log_file, stderr=subprocess.STDOUT,
                                        stdin=subprocess.DEVNULL, env=self.env,
                                        start_new_session=True)
            except OSError as e:
                return CaseResult(error=f"cannot start {cmd[0]}: {e.strerror}")
            with self.lock:
                self.running.add(proc)
            try:
                code = proc.wait(timeout=self.timeout)
            except subprocess.TimeoutExpired:
                self.stop(proc)
                return CaseResult(error=f"timed out after {self.timeout:g} s (timeout in the "
                                        f"sweep file); see {log}")
            finally:
                with self.lock:
                    self.running.discard(proc)
        return self.judge(code, summary, log)

    @staticmethod
    def judge(code: int, summary: Path, log: Path) -> CaseResult:
        """A case is ok only if it exited 0 and its summary says ok; otherwise say why."""
        if not summary.exists():
            tail = last_log_line(log)
            return CaseResult(error=f"exit status {code}, no summary.yaml"
                                    + (f": {tail}" if tail else f"; see {log}"))
        result = read_summary(summary)
        if code != 0 and result.status == "ok":
            result.status, result.error = "failed", f"exit status {code} although summary.yaml says ok"
        if result.status == "failed" and not result.error:
            result.error = f"exit status {code}; " + (last_log_line(log) or f"see {log}")
        return result

    @staticmethod
    def stop(proc: subprocess.Popen) -> None:
        """SIGTERM the case's process group, then SIGKILL if it lingers."""
        for sig, grace in ((signal.SIGTERM, 10), (signal.SIGKILL, 5)):
            try:
                os.killpg(proc.pid, sig)
            except ProcessLookupError:
                return
            try:
                proc.wait(timeout=grace)
                return
            except subprocess.TimeoutExpired:
                continue

    def stop_all(self) -> None:
        with self.lock:
            procs = list(self.running)
        for proc in procs:
            self.stop(proc)


def can_resume(out_dir: Path, cmd: List[str]) -> Optional[CaseResult]:
    """With --resume, a case already run with the same command and status ok is not run again."""
    try:
        recorded = yaml.safe_load((out_dir / "case.yaml").read_text()).get("command")
    except (OSError, yaml.YAMLError, AttributeError):
        return None
    if recorded != cmd or not (out_dir / "summary.yaml").exists():
        return None
    result = read_summary(out_dir / "summary.yaml")
    return result if result.status == "ok" else None


def run_cases(sweep: Sweep, runner_cmd: List[str], out: Path, env: Dict[str, str],
              parallel: int, resume: bool) -> List[CaseResult]:
    """Runs every case (at most `parallel` at once) and reports each as it finishes."""
    runner = Runner(env, sweep.timeout)
    print_lock = threading.Lock()
    n = len(sweep.cases)

    def one(k: int) -> CaseResult:
        out_dir = out / f"case_{k}"
        cmd = case_command(runner_cmd, sweep.base, out_dir, {**sweep.common, **sweep.cases[k]},
                           sweep.run_args)
        start = time.monotonic()
        result = can_resume(out_dir, cmd) if resume else None
        how = "reused" if result else None
        if result is None:
            result = runner.run(cmd, out_dir)
        with print_lock:
            label = " ".join(f"{key}={format_value(v)}" for key, v in sweep.cases[k].items())
            took = how or f"{time.monotonic() - start:.1f} s"
            why = f": {result.error}" if result.status != "ok" and result.error else ""
            print(f"[{k + 1}/{n}] case_{k} {label}: {result.status} ({took}){why}", flush=True)
        return result

    with ThreadPoolExecutor(max_workers=parallel) as pool:
        futures = [pool.submit(one, k) for k in range(n)]
        try:
            return [f.result() for f in futures]
        except KeyboardInterrupt:
            for f in futures:
                f.cancel()
            runner.stop_all()
            raise


# ---------------------------------------------------------------------------------------------
# Tables
# ---------------------------------------------------------------------------------------------

def result_names(sweep: Sweep, rows: List[CaseResult]) -> List[str]:
    """The results to tabulate: those the sweep names, else every one any case reported."""
    if sweep.results is not None:
        return sweep.results
    names: List[str] = []
    for row in rows:
        names += [name for name in row.results if name not in names]
    return names


def override_columns(sweep: Sweep) -> List[str]:
    """The override keys that vary between cases, in order of first appearance."""
    keys: List[str] = []
    for case in sweep.cases:
        keys += [k for k in case if k not in keys]
    return keys


def sweep_table(sweep: Sweep, rows: List[CaseResult], names: List[str]):
    """sweep.csv as a header and rows of cells (numbers unformatted, None for empty)."""
    keys = override_columns(sweep)
    header = ["case"] + keys + ["status", "wall_seconds", "peak_memory_mb"] + names + ["error"]
    table = []
    for k, (case, row) in enumerate(zip(sweep.cases, rows)):
        table.append([f"case_{k}"] + [case.get(key) for key in keys]
                     + [row.status, row.wall_seconds, row.peak_memory_mb]
                     + [row.results.get(name) for name in names] + [row.error])
    return header, table


def csv_cell(value: Any) -> str:
    """Full precision in the CSV (repr), so that study arithmetic on it loses nothing."""
    if value is None:
        return ""
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, (list, dict)):
        return format_value(value)
    return str(value)


def screen_cell(value: Any) -> str:
    """Six significant digits on screen: enough to read, short enough to fit."""
    if isinstance(value, float):
        return f"{value:.6g}"
    return csv_cell(value)


def write_csv(path: Path, header: List[str], table: List[List[Any]]) -> None:
    with open(path, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(header)
        writer.writerows([[csv_cell(c) for c in row] for row in table])


def print_table(header: List[str], table: List[List[Any]]) -> None:
    """An aligned text table; the error column (last, free text) is left unpadded."""
    cells = [header] + [[screen_cell(c) for c in row] for row in table]
    widths = [max(len(r[i]) for r in cells) for i in range(len(header))]
    for r in cells:
        print("  ".join(c.ljust(w) for c, w in zip(r, widths)).rstrip())


# ---------------------------------------------------------------------------------------------
# The study
# ---------------------------------------------------------------------------------------------

STUDY_HEADER_TAIL = ["r", "status", "wall_seconds", "peak_memory_mb", "value", "error",
                     "relative_error", "error_vs", "order_local", "convergence", "order",
                     "extrapolated", "gci_fine"]


def numeric(value: Any) -> Optional[float]:
    """A result as a float, or None when it is absent or not a number (a failed level)."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return None
    return float(value)


def study_rows(sweep: Sweep, rows: List[CaseResult], names: List[str]):
    """study.csv: one row per result and level; the three-finest estimate repeated on each row
    of its result so that any row can be read on its own (filter by result, take any)."""
    study = sweep.study
    header = ["result", "level", "case"] + study.keys + STUDY_HEADER_TAIL
    table, estimates = [], {}
    for name in names:
        values = [numeric(row.results.get(name)) if row.status == "ok" else None for row in rows]
        est = study_math.three_level_estimate(values, study.ratios, study.safety_factor)
        estimates[name] = est
        if name in study.exact:
            reference, vs = study.exact[name], "exact"
        elif est.extrapolated is not None:
            reference, vs = est.extrapolated, "extrapolated"
        else:
            reference, vs = None, f"none ({est.convergence})"
        absolute, relative = study_math.level_errors(values, reference)
        orders = study_math.local_orders(values, study.ratios)
        for k, row in enumerate(rows):
            table.append([name, k, f"case_{k}"] + list(study.levels[k])
                         + [study.ratios[k - 1] if k else None, row.status, row.wall_seconds,
                            row.peak_memory_mb, values[k], absolute[k], relative[k], vs,
                            orders[k], est.convergence, est.order_text(), est.extrapolated,
                            est.gci_fine])
    return header, table, estimates


def print_study(sweep: Sweep, names: List[str], estimates, rows: List[CaseResult]) -> None:
    """Per result: how it converges, its order, where it is going, and the finest level's GCI."""
    study = sweep.study
    print(f"\nstudy: {len(study.levels)} levels of {', '.join(study.keys)}; r = "
          f"{', '.join(f'{r:.4g}' for r in study.ratios)} ({study.ratio_note}); "
          f"three finest levels; Fs = {study.safety_factor:g}")
    header = ["result", "finest", "convergence", "order", "extrapolated", "gci_fine_%"]
    table = []
    for name in names:
        est = estimates[name]
        finest = numeric(rows[-1].results.get(name)) if rows[-1].status == "ok" else None
        order = est.order if est.order is not None else est.order_text()
        gci = 100 * est.gci_fine if est.gci_fine is not None else None
        table.append([name, finest, est.convergence, order, est.extrapolated, gci])
    print_table(header, table)


def plot_study(path: Path, sweep: Sweep, names: List[str], table: List[List[Any]],
               header: List[str]) -> None:
    """study.png: error against wall time per level, log-log, one line per result.

    Relative errors, so that results of different sizes and units share the axes (absolute where
    the reference is 0). The point is the cost of accuracy: a line's slope is error per second.
    """
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    col = {h: i for i, h in enumerate(header)}
    fig, ax = plt.subplots(figsize=(7, 5))
    plotted = 0
    for name in names:
        mine = [r for r in table if r[col["result"]] == name]
        use_rel = any(r[col["relative_error"]] is not None for r in mine)
        err_col = col["relative_error"] if use_rel else col["error"]
        keys = slice(col["case"] + 1, col["r"])  # the refined keys' values label the points
        pts = [(r[col["wall_seconds"]], r[err_col], "/".join(csv_cell(v) for v in r[keys]))
               for r in mine if _positive(r[col["wall_seconds"]]) and _positive(r[err_col])]
        if not pts:
            continue
        vs = mine[0][col["error_vs"]]
        label = f"{name} (vs {vs}{'' if use_rel else ', absolute'})"
        ax.loglog([p[0] for p in pts], [p[1] for p in pts], "o-", label=label)
        for t, e, level in pts:
            ax.annotate(level, (t, e), textcoords="offset points", xytext=(4, 4), fontsize=7)
        plotted += 1
    ax.set_xlabel("wall time per level [s]")
    ax.set_ylabel("relative error |f - f_ref| / |f_ref|")
    ax.set_title(f"{sweep.name}: error against cost (labels: {', '.join(sweep.study.keys)})")
    ax.grid(True, which="both", alpha=0.3)
    if plotted:
        ax.legend(fontsize=8)
    else:
        ax.text(0.5, 0.5, "no positive error and wall time to plot", ha="center",
                transform=ax.transAxes)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def _positive(v: Any) -> bool:
    return isinstance(v, (int, float)) and math.isfinite(v) and v > 0


# ---------------------------------------------------------------------------------------------
# main
# ---------------------------------------------------------------------------------------------

class OneLineErrorParser(argparse.ArgumentParser):
    """A bad option is a SweepError (exit 2, one line), like a bad key in the sweep file."""

    def error(self, message: str):
        raise SweepError(f"{message}; see ./run sweep --help")


def parse_args(argv: List[str]) -> argparse.Namespace:
    parser = OneLineErrorParser(
        prog="./run sweep", description="A parameter sweep or refinement study (docs/sweeps.md).")
    parser.add_argument("sweep_file", metavar="SWEEP.yaml")
    parser.add_argument("--root", default=str(Path(__file__).resolve().parents[2]),
                        help="the urosim checkout (its ./run runs each case)")
    parser.add_argument("--build", help="build dir passed to the cases as UROSIM_BUILD_DIR")
    parser.add_argument("--out", help="out dir (default ROOT/out/<sweep name>)")
    parser.add_argument("--runner", help="command used instead of ROOT/run, e.g. "
                                         "'/usr/bin/python3 fake_run.py'; gets the same arguments")
    parser.add_argument("--parallel", type=int, help="cases at once (overrides the sweep file)")
    parser.add_argument("--resume", action="store_true",
                        help="reuse cases already run ok with the same command")
    parser.add_argument("--dry-run", action="store_true", help="print the case commands and exit")
    return parser.parse_args(argv)


def runner_command(args: argparse.Namespace) -> List[str]:
    """The command each case starts with: --runner (split like a shell would) or ROOT/run."""
    if args.runner is None:
        run = Path(args.root) / "run"
        if not os.access(run, os.X_OK):
            raise SweepError(f"--root: '{args.root}' has no executable run script")
        return [str(run.resolve())]
    cmd = shlex.split(args.runner)
    if not cmd:
        raise SweepError("--runner: empty command")
    if shutil.which(cmd[0]) is None:
        raise SweepError(f"--runner: '{cmd[0]}' not found or not executable")
    return cmd


def main(argv: List[str]) -> int:
    args = parse_args(argv)
    sweep_file = Path(args.sweep_file).resolve()
    try:
        sweep = load_sweep(sweep_file)
    except SweepError as e:
        raise SweepError(f"{args.sweep_file}: {e}")
    runner_cmd = runner_command(args)
    parallel = sweep.parallel if args.parallel is None else args.parallel
    if parallel < 1:
        raise SweepError(f"--parallel: {parallel} — an integer >= 1 expected")
    out = Path(args.out).resolve() if args.out else Path(args.root).resolve() / "out" / sweep.name

    if args.dry_run:
        for k, case in enumerate(sweep.cases):
            cmd = case_command(runner_cmd, sweep.base, out / f"case_{k}", {**sweep.common, **case},
                               sweep.run_args)
            print(shlex.join(cmd))
        return 0

    out.mkdir(parents=True, exist_ok=True)
    env = dict(os.environ)
    if args.build:
        env["UROSIM_BUILD_DIR"] = str(Path(args.build).resolve())
    kind = "study" if sweep.study else "sweep"
    print(f"{kind} {sweep.name}: {len(sweep.cases)} cases of {sweep.base}, {parallel} at once, "
          f"into {out}", flush=True)

    rows = run_cases(sweep, runner_cmd, out, env, parallel, args.resume)
    names = result_names(sweep, rows)
    warn_missing_results(rows, names)
    header, table = sweep_table(sweep, rows, names)
    write_csv(out / "sweep.csv", header, table)
    print()
    print_table(header, table)
    print(f"\n{out / 'sweep.csv'}")

    if sweep.study:
        s_header, s_table, estimates = study_rows(sweep, rows, names)
        write_csv(out / "study.csv", s_header, s_table)
        plot_study(out / "study.png", sweep, names, s_table, s_header)
        print_study(sweep, names, estimates, rows)
        print(f"\n{out / 'study.csv'}\n{out / 'study.png'}")

    failed = sum(row.status != "ok" for row in rows)
    if failed:
        print(f"\nsweep: {failed} of {len(rows)} cases failed", file=sys.stderr)
    return 1 if failed else 0


def warn_missing_results(rows: List[CaseResult], names: List[str]) -> None:
    """A result the sweep asks for but an ok case did not report: usually a misspelt name."""
    for k, row in enumerate(rows):
        if row.status != "ok":
            continue
        missing = [n for n in names if n not in row.results]
        if missing:
            print(f"sweep: case_{k}: no result {', '.join(missing)} in summary.yaml (it has: "
                  f"{', '.join(row.results) or 'none'})", file=sys.stderr)


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except SweepError as error:
        print(f"sweep: {error}", file=sys.stderr)
        sys.exit(2)
    except KeyboardInterrupt:
        print("sweep: interrupted; running cases stopped", file=sys.stderr)
        sys.exit(130)
