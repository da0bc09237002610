#!/usr/bin/python3
"""Overhead of `raceway.run` (Python API, docs/python.md) over `raceway run` of the same case
(issue 18, "Speed": at most 5 % for a 1 s simulation).

    PYTHONPATH=build/python /usr/bin/python3 bench/python_overhead.py [build/bin/raceway] [CASE]

Default case: examples/thesis_2dof.toml with duration 1 s (20 kHz, 30 channels). Both are timed
end to end from Python, alternating, 7 times each: the CLI as a process (start-up, case, run,
HDF5 file), the API in process (case, run, the columns in memory, one array taken), in wall
time and in CPU time (user + system: on a loaded machine the wall time is mostly waiting for a
core, the CPU time is the work). Also the in-run wall time each reports (attribute wall_time:
the integration and the recording of rows, to HDF5 for the CLI, to memory for the API). Prints
the medians and their ratio.
"""

import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time

import raceway

HERE = os.path.dirname(os.path.abspath(__file__))
cli = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "..", "build", "bin", "raceway")
source = sys.argv[2] if len(sys.argv) > 2 else os.path.join(HERE, "..", "examples",
                                                            "thesis_2dof.toml")
with tempfile.TemporaryDirectory() as scratch:
    case = raceway.Case.from_file(source).set("simulation.duration", "1 s")
    path = os.path.join(scratch, "case.toml")
    with open(path, "w") as f:
        f.write(case.text)
    case = raceway.Case.from_file(path)
    out = os.path.join(scratch, "run.h5")
    cli_total, api_total, cli_run, api_run, cli_cpu, api_cpu = [], [], [], [], [], []

    def children_cpu():
        u = resource.getrusage(resource.RUSAGE_CHILDREN)
        return u.ru_utime + u.ru_stime

    for _ in range(7):
        t, c = time.perf_counter(), children_cpu()
        subprocess.run([cli, "run", path, "-o", out, "--quiet"], check=True, capture_output=True)
        cli_total.append(time.perf_counter() - t)
        cli_cpu.append(children_cpu() - c)
        cli_run.append(raceway.load(out).numeric_attributes["wall_time"])
        t, c = time.perf_counter(), time.process_time()
        r = raceway.run(case)
        r["shaft.x"]
        api_total.append(time.perf_counter() - t)
        api_cpu.append(time.process_time() - c)
        api_run.append(r.numeric_attributes["wall_time"])
    m = statistics.median
    print(f"{len(r.time)} rows x {len(r.names)} channels")
    print(f"end to end: CLI {m(cli_total):.3f} s, Python {m(api_total):.3f} s, "
          f"Python/CLI = {m(api_total) / m(cli_total):.3f}")
    print(f"CPU time:   CLI {m(cli_cpu):.3f} s, Python {m(api_cpu):.3f} s, "
          f"Python/CLI = {m(api_cpu) / m(cli_cpu):.3f}")
    print(f"in the run: CLI {m(cli_run):.3f} s, Python {m(api_run):.3f} s, "
          f"Python/CLI = {m(api_run) / m(cli_run):.3f}")
