#!/usr/bin/python3
"""Raceway from Python, step by step (docs/python.md): a case built in code from the catalogue,
a preload sweep, the radial natural frequency against the preload, and a simulated outer-race
fault diagnosed from its vibration.

    cmake --build build && PYTHONPATH=build/python /usr/bin/python3 examples/python/preload_study.py

Writes preload_study.png in the working directory (about 15 s on one core).
"""

import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import raceway  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))

# 1. A case in code: a 20 kg rigid shaft (x, y) on a back-to-back pair of catalogue bearings.
print([b.name for b in raceway.catalogue()])


def bearing(name, position, orientation):
    return {"type": "bearing", "name": name, "between": ["shaft", "ground"],
            "positions": [position, position], "orientation": orientation, "preload": "100 N",
            "bearing": {"catalogue": "Harris 218 angular contact"}}


case = raceway.Case.from_dict({
    "simulation": {"duration": "0.1 s", "sample_rate": "20 kHz"},
    "body": [{"name": "shaft", "dofs": ["x", "y"], "mass": "20 kg", "damping": "500 N*s/m",
              "speed": {"type": "constant", "speed": "3000 rpm"}}],
    "connector": [bearing("front", "-150 mm", "+z"), bearing("rear", "150 mm", "-z")],
    "load": [{"type": "gravity", "direction": "x"}],
})
case.validate()

# 2. Sweep the preload of both bearings together (a zip: case i takes value i of each axis).
preloads = [50, 100, 200, 400, 800, 1600]
values = [f"{p} N" for p in preloads]
dataset = raceway.sweep({
    "sweep": {"base": case, "combination": "zip",
              "axis": [{"key": "connector[front].preload", "values": values},
                       {"key": "connector[rear].preload", "values": values}],
              "output": [{"name": "x_p2p", "type": "peak_to_peak", "signal": "shaft.x",
                          "skip": "0.05 s"}]},
}, jobs=2)
print(dataset)

# 3. The radial natural frequency at each preload (raceway modes of each case).
first_mode = [raceway.modes(case.copy().set("connector[front].preload", v)
                            .set("connector[rear].preload", v)).frequency[0] for v in values]

fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4))
left.semilogx(preloads, first_mode, "o-")
left.set(xlabel="preload [N]", ylabel="first natural frequency [Hz]")
right.semilogx(preloads, 1e6 * dataset.outputs["x_p2p"], "o-")
right.set(xlabel="preload [N]", ylabel="shaft x peak-to-peak [µm]")
fig.tight_layout()
fig.savefig("preload_study.png", dpi=100)

# 4. A fault: the CWRU drive-end bearing with an outer-race pit, 1 s, diagnosed from the housing.
fault = raceway.Case.from_file(os.path.join(HERE, "..", "cwru_6205_outer_pit.toml"))
results = raceway.run(fault, duration="1 s")
acceleration = results["housing.acceleration.x"]  # [m/s^2], a view into results
diagnosis = raceway.diagnose(acceleration, results.numeric_attributes["sample_rate"],
                             "SKF 6205-2RS JEM", "1797 rpm")
print("verdict:", diagnosis["verdict"], "-", diagnosis["reason"])
sys.exit(0 if diagnosis["verdict"] == "outer" else 1)
