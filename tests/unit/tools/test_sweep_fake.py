"""sweep.py end to end with a fake runner (tests/unit/tools/fake_run.py) instead of ./run.

The fake writes summary.yaml with f = 1 + 0.5 h^2 and g = 2 - h, h = 1 / solid.mesh.around, so a
study over solid.mesh.around must observe orders 2 and 1 and extrapolate to 1 and 2.

Run: /usr/bin/python3 -m unittest discover -s tests/unit/tools -p 'test_sweep_fake.py'
"""

import csv
import subprocess
import sys
import tempfile
import textwrap
import unittest
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[2]
SWEEP = ROOT / "common" / "tools" / "sweep.py"
FAKE = HERE / "fake_run.py"
PY = "/usr/bin/python3"

sys.path.insert(0, str(ROOT / "common" / "tools"))
import sweep as sweep_py  # noqa: E402


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


class FakeSweep(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = Path(self.tmp.name)
        (self.dir / "scene.yaml").write_text("scene: fake\nsolid: {mesh: {around: 16}}\n")
        self.out = self.dir / "out"

    def tearDown(self):
        self.tmp.cleanup()

    def sweep(self, text, *options):
        """Writes the sweep file, runs sweep.py with the fake runner; returns the process."""
        file = self.dir / "sweep.yaml"
        file.write_text(textwrap.dedent(text))
        cmd = [PY, str(SWEEP), "--root", str(self.dir), "--build", str(self.dir / "build"),
               str(file), "--out", str(self.out), "--runner", f"{PY} {FAKE}", *options]
        return subprocess.run(cmd, capture_output=True, text=True, timeout=120)

    def test_study_observes_the_orders_and_extrapolates(self):
        proc = self.sweep("""\
            sweep: fake_study
            base: scene.yaml
            set: {solid.threads: 1}
            results: [f, g]
            study:
              key: solid.mesh.around
              levels: [16, 24, 34]
            """)
        self.assertEqual(proc.returncode, 0, proc.stdout + proc.stderr)

        rows = read_csv(self.out / "sweep.csv")
        self.assertEqual([r["case"] for r in rows], ["case_0", "case_1", "case_2"])
        self.assertEqual([r["solid.mesh.around"] for r in rows], ["16", "24", "34"])
        self.assertEqual({r["status"] for r in rows}, {"ok"})
        for r in rows:
            h = 1.0 / int(r["solid.mesh.around"])
            self.assertAlmostEqual(float(r["f"]), 1 + 0.5 * h ** 2, delta=1e-15)
            self.assertAlmostEqual(float(r["wall_seconds"]), int(r["solid.mesh.around"]) / 100)
            self.assertAlmostEqual(float(r["peak_memory_mb"]), 10.0 * int(r["solid.mesh.around"]))
            self.assertTrue((self.out / r["case"] / "log.txt").is_file())
        self.assertNotIn("solid.threads", rows[0])  # `set` is common to all: not a column

        study = read_csv(self.out / "study.csv")
        self.assertEqual(len(study), 6)  # 2 results x 3 levels
        f_rows = [r for r in study if r["result"] == "f"]
        g_rows = [r for r in study if r["result"] == "g"]
        self.assertEqual({r["convergence"] for r in study}, {"monotone"})
        self.assertAlmostEqual(float(f_rows[0]["order"]), 2.0, delta=1e-6)
        self.assertAlmostEqual(float(f_rows[0]["extrapolated"]), 1.0, delta=1e-9)
        self.assertAlmostEqual(float(g_rows[0]["order"]), 1.0, delta=1e-6)
        self.assertAlmostEqual(float(g_rows[0]["extrapolated"]), 2.0, delta=1e-9)
        self.assertEqual(f_rows[0]["r"], "")
        self.assertAlmostEqual(float(f_rows[1]["r"]), 1.5)
        self.assertAlmostEqual(float(f_rows[2]["r"]), 34 / 24)
        self.assertEqual(f_rows[0]["error_vs"], "extrapolated")
        self.assertAlmostEqual(float(f_rows[2]["error"]), 0.5 / 34 ** 2, delta=1e-9)
        self.assertAlmostEqual(float(f_rows[2]["order_local"]), 2.0, delta=1e-6)
        gci = float(f_rows[0]["gci_fine"])
        self.assertAlmostEqual(gci, 1.25 * (0.5 / 34 ** 2) / (1 + 0.5 / 34 ** 2), delta=1e-9)

        png = self.out / "study.png"
        self.assertTrue(png.is_file())
        self.assertEqual(png.read_bytes()[:8], b"\x89PNG\r\n\x1a\n")
        self.assertIn("monotone", proc.stdout)

    def test_study_with_exact_values_and_several_keys(self):
        proc = self.sweep("""\
            base: scene.yaml
            study:
              keys: [solid.mesh.around, solid.mesh.along]
              levels: [[10, 40], [20, 80], [40, 160]]
              exact: {f: 1.0}
            """)
        self.assertEqual(proc.returncode, 0, proc.stdout + proc.stderr)
        study = read_csv(self.out / "study.csv")
        f_rows = [r for r in study if r["result"] == "f"]
        self.assertEqual([r["solid.mesh.along"] for r in f_rows], ["40", "80", "160"])
        self.assertEqual(f_rows[0]["error_vs"], "exact")
        for r in f_rows:
            h = 1.0 / int(r["solid.mesh.around"])
            self.assertAlmostEqual(float(r["error"]), 0.5 * h ** 2, delta=1e-14)
        self.assertAlmostEqual(float(f_rows[0]["order"]), 2.0, delta=1e-9)
        self.assertTrue((self.out / "study.png").is_file())

    def test_failed_cases_are_rows_and_exit_1(self):
        proc = self.sweep("""\
            sweep: with_failures
            base: scene.yaml
            cases:
              - {solid.mesh.around: 16}
              - {solid.mesh.around: 24, fake.fail: true}
              - {fake.crash: true}
            """)
        self.assertEqual(proc.returncode, 1, proc.stdout + proc.stderr)
        rows = read_csv(self.out / "sweep.csv")
        self.assertEqual([r["status"] for r in rows], ["ok", "failed", "failed"])
        self.assertEqual(rows[0]["error"], "")
        self.assertIn("fake blow-up", rows[1]["error"])
        self.assertIn("no summary.yaml", rows[2]["error"])
        self.assertIn("crashed", rows[2]["error"])
        self.assertEqual(rows[1]["f"], "")
        table = [line for line in proc.stdout.splitlines() if line.startswith("case_1")]
        self.assertEqual(len(table), 1)
        self.assertIn("failed", table[0])
        self.assertIn("2 of 3 cases failed", proc.stderr)

    def test_failed_level_makes_the_study_missing_not_wrong(self):
        proc = self.sweep("""\
            base: scene.yaml
            results: [f]
            study:
              keys: [solid.mesh.around, fake.fail]
              levels: [[16, false], [24, false], [34, true]]
            """)
        self.assertEqual(proc.returncode, 1, proc.stdout + proc.stderr)
        study = read_csv(self.out / "study.csv")
        self.assertEqual({r["convergence"] for r in study}, {"missing"})
        self.assertEqual(study[0]["order"], "missing")
        self.assertTrue((self.out / "study.png").is_file())

    def test_product_and_parallel(self):
        proc = self.sweep("""\
            base: scene.yaml
            parallel: 3
            product:
              solid.mesh.around: [10, 20]
              solid.effects.1.external_pressure.pressure: [2500 Ba, 3750 Ba]
            """)
        self.assertEqual(proc.returncode, 0, proc.stdout + proc.stderr)
        rows = read_csv(self.out / "sweep.csv")
        self.assertEqual([(r["solid.mesh.around"], r["solid.effects.1.external_pressure.pressure"])
                          for r in rows],
                         [("10", "2500 Ba"), ("10", "3750 Ba"), ("20", "2500 Ba"), ("20", "3750 Ba")])
        self.assertEqual(list(rows[0])[-3:], ["f", "g", "error"])  # every result when none named
        summary = (self.out / "case_1" / "summary.yaml").read_text()
        self.assertIn("3750 Ba", summary)  # the override reached the run

    def test_resume_reuses_ok_cases(self):
        text = """\
            base: scene.yaml
            cases: [{solid.mesh.around: 16}]
            """
        self.assertEqual(self.sweep(text).returncode, 0)
        log = self.out / "case_0" / "log.txt"
        log.write_text("marker\n")
        proc = self.sweep(text, "--resume")
        self.assertEqual(proc.returncode, 0, proc.stdout + proc.stderr)
        self.assertIn("reused", proc.stdout)
        self.assertEqual(log.read_text(), "marker\n")

    def test_dry_run_prints_the_commands(self):
        proc = self.sweep("""\
            base: scene.yaml
            run_args: [--np-solid, 1]
            cases: [{solid.effects.1.external_pressure.pressure: 2500 Ba, time.solid_dt: 1e-4 s}]
            """, "--dry-run")
        self.assertEqual(proc.returncode, 0, proc.stderr)
        line = proc.stdout.strip()
        self.assertIn("--set 'solid.effects.1.external_pressure.pressure=2500 Ba'", line)
        self.assertIn("--set 'time.solid_dt=1e-4 s'", line)
        self.assertTrue(line.endswith("--np-solid 1"))
        self.assertFalse(self.out.exists())

    def test_bad_sweep_files_exit_2_naming_the_key(self):
        cases = {
            "base: scene.yaml\nstudyy: {key: a, levels: [1, 2, 3]}\n": "studyy: unknown key; did you mean 'study'?",
            "base: scene.yaml\nstudy: {key: a, levels: [16, 24]}\n": "study.levels: 2 levels",
            "base: scene.yaml\nstudy: {key: a, levels: [34, 24, 16]}\n": "study.levels: r = ",
            "base: scene.yaml\nstudy: {key: a, levels: [1, 2, 3], ratio: fast}\n": "study.ratio: 'fast'",
            "base: missing.yaml\ncases: [{a: 1}]\n": "base: 'missing.yaml'",
            "base: scene.yaml\n": "cases: missing",
            "base: scene.yaml\ncases: [{a: 1}]\nproduct: {a: [1]}\n": "give exactly one of",
            "base: scene.yaml\nproduct: {a: 3}\n": "product.a: '3'",
            "base: scene.yaml\ncases: [{a: 1}]\nparallel: 0\n": "parallel: '0'",
            "base: scene.yaml\ncases: [{a: 1}\n": "YAML syntax error",
        }
        for text, expected in cases.items():
            with self.subTest(text=text):
                proc = self.sweep(text)
                self.assertEqual(proc.returncode, 2, proc.stdout + proc.stderr)
                self.assertEqual(len(proc.stderr.strip().splitlines()), 1, proc.stderr)
                self.assertIn(expected, proc.stderr)
                self.assertTrue(proc.stderr.startswith("sweep: "), proc.stderr)

    def test_bad_option_exits_2(self):
        proc = self.sweep("base: scene.yaml\ncases: [{a: 1}]\n", "--paralel", "2")
        self.assertEqual(proc.returncode, 2)
        proc = self.sweep("base: scene.yaml\ncases: [{a: 1}]\n", "--runner", "/no/such/runner")
        self.assertEqual(proc.returncode, 2)
        self.assertIn("--runner", proc.stderr)


class SweepFileParsing(unittest.TestCase):
    """The pieces of sweep.py that need no run: value formatting and study ratios."""

    def test_format_value_keeps_what_the_user_wrote(self):
        f = sweep_py.format_value
        self.assertEqual(f("2500 Ba"), "2500 Ba")
        self.assertEqual(f("1e-4 s"), "1e-4 s")
        self.assertEqual(f(24), "24")
        self.assertEqual(f(0.25), "0.25")
        self.assertEqual(f(True), "true")
        self.assertEqual(f([0, 0, "10.5 cm"]), "[0, 0, 10.5 cm]")
        self.assertEqual(f({"pressure": "4 kPa"}), "{pressure: 4 kPa}")
        self.assertEqual(f("a: b"), "'a: b'")

    def study(self, text):
        with tempfile.TemporaryDirectory() as tmp:
            (Path(tmp) / "scene.yaml").write_text("scene: x\n")
            file = Path(tmp) / "s.yaml"
            file.write_text("base: scene.yaml\n" + textwrap.dedent(text))
            return sweep_py.load_sweep(file).study

    def test_auto_ratio_from_sizes_with_units(self):
        study = self.study("study: {key: time.solid_dt, levels: [4e-4 s, 2e-4 s, 1e-4 s]}\n")
        self.assertEqual(study.ratios, [2.0, 2.0])
        self.assertIn("size (inferred)", study.ratio_note)

    def test_auto_ratio_from_counts_and_dimensions(self):
        study = self.study("study: {key: n, levels: [1000, 8000, 64000], dimensions: 3}\n")
        self.assertAlmostEqual(study.ratios[0], 2.0, delta=1e-12)
        self.assertAlmostEqual(study.ratios[1], 2.0, delta=1e-12)

    def test_given_ratios(self):
        self.assertEqual(self.study("study: {key: m, levels: [a, b, c], ratio: 2}\n").ratios,
                         [2.0, 2.0])
        self.assertEqual(self.study("study: {key: m, levels: [a, b, c], ratio: [2, 1.5]}\n").ratios,
                         [2.0, 1.5])

    def test_mixed_units_need_a_ratio(self):
        with self.assertRaises(sweep_py.SweepError) as e:
            self.study("study: {key: h, levels: [1 mm, 0.5 mm, 25 um]}\n")
        self.assertIn("one unit", str(e.exception))


if __name__ == "__main__":
    unittest.main()
