#!/usr/bin/python3
"""Launch-vibration speed target (issue 14, "Speed"): 20 s of random base excitation at
0.04 g^2/Hz flat 20-2000 Hz (8.9 grms) on one core, <= 5 s wall for the hard pair (ESA unit #22),
<= 10 s for the soft pair with snubber contact (unit #3).

    /usr/bin/python3 bench/launch_speed.py [--repeat 3] [--duration 20] [--core 0]

Runs `taskset -c CORE raceway run CASE --duration D --quiet` on the shipped campaign cases
(examples/esa/, default accuracy, their 5-channel float32 [output]) and prints the best wall
time of --repeat, its CPU time, simulated s per wall s, the integrator's steps and rhs
evaluations and, for the soft pair, the share of samples with the snubber in contact.
"""
import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RACEWAY = os.environ.get("RACEWAY", os.path.join(ROOT, "build", "bin", "raceway"))
CASES = {
    "hard #22": ("examples/esa/unit22_random_0p04_g2_Hz.toml", 5.0),
    "soft #3": ("examples/esa/unit3_random_0p04_g2_Hz.toml", 10.0),
}


def timed_run(case, out, duration, core):
    command = ["taskset", "-c", str(core), RACEWAY, "run", os.path.join(ROOT, case), "-o", out,
               "--duration", f"{duration} s", "--quiet", "--json"]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    done = subprocess.run(command, check=True, capture_output=True, text=True)
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu, json.loads(done.stdout)


def contact_share(h5):
    import h5py  # Debian python3-h5py
    import numpy as np
    with h5py.File(h5, "r") as f:
        s = f["signals"]
        keys = [k for k in s.keys() if k.startswith("snubber")]
        if not keys:
            return 0.0
        force = np.max([np.abs(np.asarray(s[k][:], dtype=float)) for k in keys], axis=0)
    return float(np.mean(force > 0.0))


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--duration", type=float, default=20.0)
    parser.add_argument("--core", type=int, default=0)
    args = parser.parse_args(argv)
    print(f"{'case':<10} {'wall [s]':>9} {'cpu [s]':>8} {'target':>7} {'sim s/wall s':>13} "
          f"{'steps':>8} {'rhs':>9} {'snubber contact':>16}")
    with tempfile.TemporaryDirectory(prefix="raceway_launch_speed_") as work:
        for name, (case, target) in CASES.items():
            out = os.path.join(work, "run.h5")
            best = None
            for _ in range(args.repeat):
                result = timed_run(case, out, args.duration, args.core)
                if best is None or result[0] < best[0]:
                    best = result
            wall, cpu, summary = best
            steps = summary.get("steps", summary.get("integrator", {}).get("steps", "?"))
            rhs = summary.get("rhs_evaluations",
                              summary.get("integrator", {}).get("rhs_evaluations", "?"))
            print(f"{name:<10} {wall:>9.2f} {cpu:>8.2f} {target:>7.0f} "
                  f"{args.duration / wall:>13.2f} {steps:>8} {rhs:>9} "
                  f"{100 * contact_share(out):>15.2f}%")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
