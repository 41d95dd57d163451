#!/usr/bin/python3
"""A stand-in for ./run SCENE.yaml --out DIR --set k=v ...: writes DIR/summary.yaml, no simulation.

It lets sweep.py be tested before the executables exist (sweep.py --runner "python3 fake_run.py").
It takes the same arguments as ./run and reads these overrides:

  solid.mesh.around=N   the level: result f = 1 + 0.5 h^2 with h = 1/N (order 2, f0 = 1), and
                        g = 2 - h (order 1); wall_seconds = N / 100, peak memory 10 N MB
  fake.fail=true        a failed run: summary status failed with an error, exit status 3
  fake.crash=true       a run that dies before writing any summary, exit status 3
Other overrides are echoed into the summary (under `overrides`) and otherwise ignored.
"""

import sys
from pathlib import Path

import yaml


def parse(argv):
    """scene, out dir and {key: value} from ./run's command line (values parsed as YAML)."""
    scene, out, sets = argv[0], None, {}
    k = 1
    while k < len(argv):
        if argv[k] == "--out":
            out = argv[k + 1]
            k += 2
        elif argv[k] == "--set":
            key, _, value = argv[k + 1].partition("=")
            sets[key] = yaml.safe_load(value)
            k += 2
        else:
            k += 1  # ./run options the fake does not need (--np-solid ...)
    return scene, out, sets


def main(argv):
    scene, out, sets = parse(argv)
    if not Path(scene).is_file():
        print(f"run: scene file '{scene}' not found", file=sys.stderr)
        return 2
    out_dir = Path(out)
    out_dir.mkdir(parents=True, exist_ok=True)
    print(f"fake run of {scene} with {sets}")
    if sets.get("fake.crash"):
        print("fake: crashed before writing a summary", file=sys.stderr)
        return 3
    level = int(sets.get("solid.mesh.around", 10))
    h = 1.0 / level
    summary = {
        "scene": Path(scene).stem,
        "status": "ok",
        "error": None,
        "wall_seconds": level / 100.0,
        "peak_memory_mb": {"solid": 10.0 * level},
        "results": {"f": 1.0 + 0.5 * h ** 2, "g": 2.0 - h},
        "overrides": {k: str(v) for k, v in sets.items()},
    }
    code = 0
    if sets.get("fake.fail"):
        summary.update(status="failed", error="solid: fake blow-up at step 12 (as asked)", results={})
        code = 3
    (out_dir / "summary.yaml").write_text(yaml.safe_dump(summary, sort_keys=False))
    return code


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
