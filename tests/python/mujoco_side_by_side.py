#!/usr/bin/env python3
"""Plant vs MuJoCo, side by side on this machine: CPU cost per simulated millisecond.

A benchmark, not a test: nothing in the test suite runs it, and MuJoCo is not in
tests/python/requirements.txt. Install it into the venv once, then run from the
workspace root:

    target/venv/bin/python -m pip install mujoco==4.1.0
    target/venv/bin/python tests/python/mujoco_side_by_side.py

What it does:

1. builds `cargo build --release -p fmu-plant --example mujoco_side_by_side`;
2. asks that example for the MJCF of the plant's own planar A1 (`... -- mjcf`: masses,
   CoMs, I_yy, link lengths, collision radii, joint ranges, motor PD, ground, start poses,
   all read from the plant's PlanarModel / PlantConfig::default(), see the example's
   docs) and writes it to target/mujoco/a1_planar.xml;
3. in `--blocks` interleaved blocks, runs the example's `time --rounds R` (our plant, 1 ms
   communication step = 10 internal steps of 0.1 ms) as a subprocess, then R rounds of
   each MuJoCo configuration in this process, for both scenarios (`stand`: feet on the
   ground, joint PD holding the home pose; `drop5`: released 5 cm above the ground);
4. prints one table: µs of thread CPU time (CLOCK_THREAD_CPUTIME_ID on both sides) per
   simulated ms, median and p99 over all rounds (one round = 1 s simulated from the same
   start state), the plant / MuJoCo ratio, and the trunk height after 1 s in each
   simulator (and its minimum over the landing) so that one sees both really stand.

MuJoCo configurations: its usual 1 ms step with `implicitfast` (MuJoCo defaults
otherwise: Newton solver, pyramidal cone, condim 3 with friction 0.8 on every geom,
default solref/solimp), the same at 0.5 ms, and at 1 ms with Menagerie's contact options
for the A1 (elliptic cone, impratio 100, feet condim 6 with friction 0.8 0.02 0.01,
solimp 0.015 1 0.031, priority 1).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
EXAMPLE = "mujoco_side_by_side"
SCENARIOS = ("stand", "drop5")
ROUND_S = 1.0

INSTALL = f"{sys.executable} -m pip install mujoco==4.1.0"


def load_avg() -> str:
    return " ".join(f"{v:.2f}" for v in os.getloadavg())


def cpu_model() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown"


def build(no_build: bool) -> Path:
    exe = ROOT / "target" / "release" / "examples" / EXAMPLE
    if not no_build:
        cmd = ["cargo", "build", "--release", "-q", "-p", "fmu-plant", "--example", EXAMPLE]
        print("+", " ".join(cmd), file=sys.stderr)
        subprocess.run(cmd, cwd=ROOT, check=True)
    if not exe.exists():
        sys.exit(f"{exe} missing: build it with cargo build --release -p fmu-plant --example {EXAMPLE}")
    return exe


def mujoco_configs(mujoco, xml: str):
    """(label, step_ms, compiled model) for each MuJoCo setup."""

    def compile_(step_s: float, menagerie_contact: bool):
        spec = mujoco.MjSpec.from_string(xml)
        spec.option.timestep = step_s
        spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
        if menagerie_contact:
            spec.option.cone = mujoco.mjtCone.mjCONE_ELLIPTIC
            spec.option.impratio = 100.0
            for name in ("front_foot", "rear_foot"):
                g = spec.geom(name)
                g.condim = 6
                g.friction = [0.8, 0.02, 0.01]
                g.solimp[:3] = [0.015, 1.0, 0.031]
                g.priority = 1
        return spec.compile()

    return [
        ("MuJoCo implicitfast", 1.0, compile_(1e-3, False)),
        ("MuJoCo implicitfast", 0.5, compile_(5e-4, False)),
        ("MuJoCo implicitfast, Menagerie contact", 1.0, compile_(1e-3, True)),
    ]


def check_same_dynamics(mujoco, model, exe: Path) -> float:
    """Largest relative difference between the plant model's M(q), h(q, q̇) and MuJoCo's qM,
    qfrc_bias on the generated MJCF, over the example's test states. Exits if they differ
    beyond rounding: the two simulators would not be stepping the same robot."""
    res = subprocess.run([str(exe), "dynamics"], capture_output=True, text=True, check=True)
    data = mujoco.MjData(model)
    worst = 0.0
    for line in res.stdout.splitlines():
        s = json.loads(line)
        data.qpos[:] = s["q"]
        data.qvel[:] = s["qd"]
        mujoco.mj_forward(model, data)
        m = np.zeros((model.nv, model.nv))
        mujoco.mj_fullM(model, data, m)
        m_ref, h_ref = np.asarray(s["M"]), np.asarray(s["h"])
        dm = np.max(np.abs(m - m_ref)) / np.max(np.abs(m_ref))
        dh = np.max(np.abs(data.qfrc_bias - h_ref)) / np.max(np.abs(h_ref))
        worst = max(worst, dm, dh)
    if worst > 1e-9:
        sys.exit(f"MJCF and plant model differ: max relative |dM|, |dh| = {worst:.3e}")
    return worst


def mujoco_reference(mujoco, model, key: str) -> dict:
    """Untimed run of 1 s: the state at the end and the lowest trunk height on the way."""
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key(key).id)
    n = round(ROUND_S / model.opt.timestep)
    z_min = float("inf")
    for _ in range(n):
        mujoco.mj_step(model, data)
        z_min = min(z_min, float(data.qpos[1]))
    feet = {model.geom("front_foot").id, model.geom("rear_foot").id}
    touching = {
        model.geom(int(g)).name: -float(c.dist)
        for c in data.contact[: data.ncon]
        for g in (c.geom1, c.geom2)
        if int(g) in feet
    }
    return {
        "trunk_x_m": float(data.qpos[0]),
        "trunk_z_m": float(data.qpos[1]),
        "pitch_rad": float(data.qpos[2]),
        "trunk_z_min_m": z_min,
        "feet_touching": sorted(touching),
        "foot_penetration_m": [touching.get("front_foot", 0.0), touching.get("rear_foot", 0.0)],
    }


def mujoco_rounds(mujoco, model, key: str, rounds: int) -> list[float]:
    """`rounds` timed rounds of 1 s simulated, µs of thread CPU per simulated ms (after one
    warm-up round). One mj_step call with nstep per round, so the Python overhead is one call."""
    data = mujoco.MjData(model)
    kid = model.key(key).id
    n = round(ROUND_S / model.opt.timestep)
    out = []
    for r in range(rounds + 1):
        mujoco.mj_resetDataKeyframe(model, data, kid)
        t0 = time.thread_time_ns()
        mujoco.mj_step(model, data, nstep=n)
        t1 = time.thread_time_ns()
        if r > 0:
            out.append((t1 - t0) / 1e3 / (ROUND_S * 1e3))
    return out


def plant_rounds(exe: Path, rounds: int) -> dict[str, dict]:
    res = subprocess.run([str(exe), "time", "--rounds", str(rounds)], capture_output=True, text=True, check=True)
    return {r["scenario"]: r for r in (json.loads(line) for line in res.stdout.splitlines() if line.strip())}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--blocks", type=int, default=5, help="interleaved blocks (plant, then MuJoCo)")
    ap.add_argument("--rounds", type=int, default=40, help="rounds of 1 s simulated per block and setup")
    ap.add_argument("--no-build", action="store_true", help="use the built example as it is")
    ap.add_argument("--json", type=Path, help="also write all rounds to this file")
    args = ap.parse_args()

    try:
        import mujoco
    except ImportError:
        print(f"MuJoCo is not installed in this interpreter. Install it with\n    {INSTALL}", file=sys.stderr)
        return 2

    exe = build(args.no_build)
    xml = subprocess.run([str(exe), "mjcf"], capture_output=True, text=True, check=True).stdout
    out_dir = ROOT / "target" / "mujoco"
    out_dir.mkdir(parents=True, exist_ok=True)
    (out_dir / "a1_planar.xml").write_text(xml)

    configs = mujoco_configs(mujoco, xml)
    same = check_same_dynamics(mujoco, configs[0][2], exe)
    load_before = load_avg()
    started = time.strftime("%Y-%m-%d %H:%M:%S %Z")

    rows: dict[tuple[str, float, str], dict] = {}
    for label, step_ms, model in configs:
        for sc in SCENARIOS:
            rows[(label, step_ms, sc)] = {"ref": mujoco_reference(mujoco, model, sc), "us": []}
    plant: dict[str, dict] = {}
    for _ in range(args.blocks):
        for sc, r in plant_rounds(exe, args.rounds).items():
            if sc in plant:
                plant[sc]["us_per_ms"] += r["us_per_ms"]
            else:
                plant[sc] = r
        for label, step_ms, model in configs:
            for sc in SCENARIOS:
                rows[(label, step_ms, sc)]["us"] += mujoco_rounds(mujoco, model, sc, args.rounds)
    load_after = load_avg()

    def stats(v):
        a = np.asarray(v)
        return float(np.median(a)), float(np.percentile(a, 99)), len(a)

    print(f"# plant vs MuJoCo, cost per simulated ms ({started})")
    print(f"# CPU: {cpu_model()}, {os.cpu_count()} logical cores; load average before {load_before}, after {load_after}")
    print(f"# MuJoCo {mujoco.__version__} (PyPI), Python {platform.python_version()}; thread CPU time on both sides")
    print(f"# one round = {ROUND_S:g} s simulated from the same start; {args.blocks} interleaved blocks x {args.rounds} rounds")
    print(f"# same robot: plant M(q), h(q, qd) vs MuJoCo qM, qfrc_bias at 3 states, max relative difference {same:.1e}")
    print("# ratio = plant median / MuJoCo median of the same scenario (issue 15 target: <= 0.2)")
    print("# z1 = trunk-origin height after 1 s, zmin = its minimum over the run (m)")
    hdr = f"{'simulator':<40} {'step':>7} {'scenario':<7} {'median':>8} {'p99':>8} {'n':>4} {'ratio':>6} {'z1':>9} {'zmin':>9}"
    print(hdr)
    print("-" * len(hdr))
    for sc in SCENARIOS:
        p = plant[sc]
        pm, pp, pn = stats(p["us_per_ms"])
        print(
            f"{'plant (Hunt-Crossley, 10 x 0.1 ms)':<40} {p['step_ms']:>5g}ms {sc:<7} {pm:>8.2f} {pp:>8.2f} {pn:>4} "
            f"{'':>6} {p['trunk_z_m']:>9.5f} {p['trunk_z_min_m']:>9.5f}"
        )
        for label, step_ms, _ in configs:
            row = rows[(label, step_ms, sc)]
            m, q, n = stats(row["us"])
            ref = row["ref"]
            print(
                f"{label:<40} {step_ms:>5g}ms {sc:<7} {m:>8.2f} {q:>8.2f} {n:>4} {pm / m:>6.2f} "
                f"{ref['trunk_z_m']:>9.5f} {ref['trunk_z_min_m']:>9.5f}"
            )
    print()
    print("# state after 1 s (x, z, pitch), feet in contact and their penetration (mm, front/rear)")
    for sc in SCENARIOS:
        p = plant[sc]
        feet = [n for n, c in zip(("front_foot", "rear_foot"), p["foot_contact"]) if c]
        pen = "/".join(f"{1e3 * v:.3f}" for v in p["foot_penetration_m"])
        print(
            f"plant  {sc:<6} x={p['trunk_x_m']:.5f} z={p['trunk_z_m']:.5f} pitch={p['pitch_rad']:+.5f} "
            f"feet={feet} penetration={pen}"
        )
        for label, step_ms, _ in configs:
            ref = rows[(label, step_ms, sc)]["ref"]
            print(
                f"{label} {step_ms:g} ms {sc:<6} x={ref['trunk_x_m']:.5f} z={ref['trunk_z_m']:.5f} "
                f"pitch={ref['pitch_rad']:+.5f} feet={ref['feet_touching']} "
                f"penetration={'/'.join(f'{1e3 * v:.3f}' for v in ref['foot_penetration_m'])}"
            )

    if args.json:
        dump = {
            "started": started,
            "load_before": load_before,
            "load_after": load_after,
            "mujoco": mujoco.__version__,
            "plant": plant,
            "mujoco_rows": [
                {"label": k[0], "step_ms": k[1], "scenario": k[2], **v} for k, v in rows.items()
            ],
        }
        args.json.write_text(json.dumps(dump, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
