"""pytest suite of the Python API (docs/python.md), run by ctest (Python.pytest) against the build:
PYTHONPATH=<build>/python, RACEWAY_CLI = the CLI of the same build, RACEWAY_SOURCE_DIR."""

import json
import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("RACEWAY_SOURCE_DIR",
                                     pathlib.Path(__file__).resolve().parents[2]))
CLI = os.environ.get("RACEWAY_CLI", str(SOURCE / "build" / "bin" / "raceway"))

# A small fast case: the thesis 2-DOF shaft (examples/thesis_2dof.toml) for 20 ms at 10 kHz.
TINY_CASE = """
[simulation]
duration = "20 ms"
sample_rate = "10 kHz"

[[body]]
name = "shaft"
dofs = ["x", "y"]
mass = "5.5 kg"
damping = "300 N*s/m"
[body.speed]
type = "constant"
speed = "5000 rpm"

[[connector]]
type = "bearing"
name = "front"
between = ["shaft", "ground"]
positions = ["-100 mm", "-100 mm"]
orientation = "+z"
preload = "10 N"
[connector.bearing]
type = "angular_contact_ball"
elements = 8
element_diameter = "7.9375 mm"
pitch_diameter = "44.96 mm"
contact_angle = "25 deg"
inner_groove_curvature = 0.52
outer_groove_curvature = 0.52

[[connector]]
type = "bearing"
name = "rear"
between = ["shaft", "ground"]
positions = ["100 mm", "100 mm"]
orientation = "-z"
preload = "10 N"
[connector.bearing]
type = "angular_contact_ball"
elements = 8
element_diameter = "7.9375 mm"
pitch_diameter = "44.96 mm"
contact_angle = "25 deg"
inner_groove_curvature = 0.52
outer_groove_curvature = 0.52

[[load]]
type = "gravity"
direction = "x"
"""


def cli(*args, check=True):
    """Run the CLI; (returncode, stdout, stderr)."""
    p = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True)
    if check and p.returncode != 0:
        raise AssertionError(f"raceway {' '.join(map(str, args))} failed: {p.stderr}")
    return p.returncode, p.stdout, p.stderr


def cli_json(*args):
    return json.loads(cli(*args, "--json")[1])


@pytest.fixture
def tiny_case_file(tmp_path):
    path = tmp_path / "tiny.toml"
    path.write_text(TINY_CASE)
    return path
