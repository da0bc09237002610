#!/usr/bin/python3
"""The ESA axial-vibration campaign of Hinque & Seiler (44th AMS, 2018) with Raceway.

Units (the paper's Table 1): #22 hard preload 160 N; #3 and #6 soft preload 20 N with springs of
250 and 900 N/mm. Runs (case files in this directory, written by --write-cases):
  random  0.000625 ... 0.04 g^2/Hz flat 20-2000 Hz (1.1, 1.6, 2.2, 4.5, 6.3, 8.9 grms), all units
  sweeps  20-2000 Hz at 2 octave/min, up and down: 1, 5, 9 g (#22); 0.5, 1 g (#3, #6)

    /usr/bin/python3 examples/esa/esa_campaign.py --tables        # Table 2 and Table 3
    /usr/bin/python3 examples/esa/esa_campaign.py --tables --duration 20
    /usr/bin/python3 examples/esa/esa_campaign.py --sweeps --band 300 1500   # Fig. 14-like
    /usr/bin/python3 examples/esa/esa_campaign.py --causes        # the named causes, one each
    /usr/bin/python3 examples/esa/esa_campaign.py --write-cases   # regenerate the case files

Table 2: the share of output (shaft + dummy mass) acceleration samples beyond 3 sigma, sigma
from Miles' formula with the f_n and Q of the linearised model (`raceway analyze --stats
--miles`: the paper uses "the natural frequencies and quality factors for small levels of
excitation"). Table 3: the largest Hertz pressure of the run's ball-race contacts (`peak`) and
the pressure at the dummy-mass load m * 3 sigma_Miles (`3s`), read off the run's own
load-pressure relation (the paper's "equal load distribution among all balls in axial
direction" is what the axial model computes). The paper's values are printed beside ours.
Walk-through and discussion of the differences: docs/launch_vibration.md.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
RACEWAY = os.environ.get("RACEWAY", os.path.join(ROOT, "build", "bin", "raceway"))
G = 9.80665

# Hinque & Seiler 2018, Table 2 [%] and Table 3 [MPa], columns 1.1 ... 8.9 grms.
GRMS = [1.1, 1.6, 2.2, 4.5, 6.3, 8.9]
PSD_G2HZ = [0.000625, 0.00125, 0.0025, 0.01, 0.02, 0.04]  # x 1980 Hz -> the grms above
PAPER_TABLE2 = {
    "3": [1.04, 0.62, 0.78, 1.54, 3.07, 5.51],
    "6": [1.41, 1.92, 1.21, 1.70, 2.88, 2.64],
    "22": [0.37, 0.37, 0.57, 0.26, 0.15, 0.29],
}
PAPER_TABLE3 = {
    "3": {"3s": [940, 1120, 1188, 1569, 1693, 1830], "peak": [1382, 1486, 1772, 2240, 2478, 2595]},
    "6": {"3s": [975, 1102, 1299, 1386, 1605, 1739], "peak": [1534, 1661, 1902, 2049, 2171, 2563]},
    "22": {"3s": [1300, 1483, 1651, 2104, 2308, 2543],
           "peak": [1541, 1762, 1949, 2457, 2613, 2899]},
}
UNITS = {
    "22": {"name": "hard", "template": "esa_hard_preload_sine.toml", "sweeps_g": [1, 5, 9]},
    "3": {"name": "soft250", "template": "esa_soft_preload_sine.toml", "sweeps_g": [0.5, 1]},
    "6": {"name": "soft900", "template": "esa_soft_preload_sine.toml", "sweeps_g": [0.5, 1],
          "replace": [('stiffness = "250 N/mm"', 'stiffness = "900 N/mm"')]},
}
OUTPUT = """
[output]
signals = ["housing.acceleration.z", "shaft.acceleration.z", "shaft.relative.z",
           "upper.force.z", "lower.force.z", "upper.max_pressure.*", "lower.max_pressure.*",
           "snubber*"]
precision = "float32"
"""


def unit_text(unit):
    """The unit's case text without [excitation]: bodies, connectors, loads of the template."""
    spec = UNITS[unit]
    with open(os.path.join(ROOT, "examples", spec["template"]), encoding="utf-8") as f:
        text = f.read()
    for old, new in spec.get("replace", []):
        assert old in text, (spec["template"], old)
        text = text.replace(old, new)
    body = text[: text.index("[excitation]")]
    # The template's header comment describes the template; ours says what this file is.
    lines = body.splitlines()
    while lines and lines[0].startswith("#"):
        lines.pop(0)
    return "\n".join(lines).strip() + "\n"


def header(unit, what):
    return (f"# ESA test unit #{unit} (Hinque & Seiler 2018, Table 1), {what}.\n"
            f"# Written by examples/esa/esa_campaign.py --write-cases from "
            f"examples/{UNITS[unit]['template']} (bodies, connectors, damping Q = 20: see there).\n"
            f"#   raceway run examples/esa/{case_name(unit, what)}.toml\n")


def case_name(unit, what):
    return f"unit{unit}_" + what.split(",")[0].replace(" ", "_").replace("^2/", "2_").replace(
        "/", "_").replace(".", "p")


def random_case(unit, psd, duration="10 s"):
    what = f"random {psd:g} g^2/Hz"
    text = unit_text(unit).replace('duration = "0.25 s"', f'duration = "{duration}"')
    text += f"""
[excitation]
type = "random"
direction = "z"
psd_frequency = ["20 Hz", "2000 Hz"]
psd = ["{psd:g} g^2/Hz", "{psd:g} g^2/Hz"]   # flat, {math.sqrt(psd * 1980):.3g} grms
seed = 1
""" + OUTPUT
    return what, header(unit, what + f", flat 20-2000 Hz ({math.sqrt(psd * 1980):.3g} grms)") + text


def sweep_case(unit, amplitude_g, up, band=(20.0, 2000.0), rate=2.0):
    lo, hi = band
    start, stop = (lo, hi) if up else (hi, lo)
    duration = 60.0 * math.log2(hi / lo) / rate
    what = f"sweep {'up' if up else 'down'} {amplitude_g:g} g"
    text = unit_text(unit).replace('duration = "0.25 s"', f'duration = "{duration:.6g} s"')
    text += f"""
[excitation]
type = "sweep"
direction = "z"
start_frequency = "{start:g} Hz"
stop_frequency = "{stop:g} Hz"
octaves_per_minute = {rate:g}
amplitude = "{amplitude_g:g} g"
""" + OUTPUT
    return what, header(unit, what + f", {start:g} -> {stop:g} Hz at {rate:g} octave/min") + text


def all_cases():
    for unit in UNITS:
        for psd in PSD_G2HZ:
            yield unit, random_case(unit, psd)
        for a in UNITS[unit]["sweeps_g"]:
            for up in (True, False):
                yield unit, sweep_case(unit, a, up)


def write_cases():
    for unit, (what, text) in all_cases():
        path = os.path.join(HERE, case_name(unit, what) + ".toml")
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
        print(path)


def check_cases():
    """The shipped case files are what --write-cases writes from the current templates, and
    one random and one sweep case per unit reads (`raceway run --duration 1 ms`; the others
    differ from it in the [excitation] values only). Exit 1 naming a stale or broken one."""
    tried = set()
    with tempfile.TemporaryDirectory(prefix="esa_check_") as work:
        for unit, (what, text) in all_cases():
            path = os.path.join(HERE, case_name(unit, what) + ".toml")
            with open(path, encoding="utf-8") as f:
                if f.read() != text:
                    print(f"{path}: differs from its template; run --write-cases", file=sys.stderr)
                    return 1
            if (unit, what.split()[0]) in tried:
                continue
            tried.add((unit, what.split()[0]))
            done = subprocess.run([RACEWAY, "run", path, "-o", os.path.join(work, "c.h5"),
                                   "--duration", "1 ms", "--quiet"], capture_output=True, text=True)
            if done.returncode != 0:
                print(f"{path}: {done.stderr}", file=sys.stderr)
                return 1
    print(f"{sum(1 for _ in all_cases())} case files up to date and readable")
    return 0


def edited(text, old, new):
    """text with `old` replaced by `new` (exactly once: a cause changes one thing)."""
    assert text.count(old) == 1, old
    return text.replace(old, new)


def run(case_text, workdir, name, duration=None):
    path = os.path.join(workdir, name + ".toml")
    with open(path, "w", encoding="utf-8") as f:
        f.write(case_text)
    out = os.path.join(workdir, name + ".h5")
    command = [RACEWAY, "run", path, "-o", out, "--quiet"]
    if duration:
        command += ["--duration", f"{duration} s"]
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)
    return out


def analyze_json(*args):
    done = subprocess.run([RACEWAY, "analyze", *args, "--json"], check=True,
                          capture_output=True, text=True)
    return json.loads(done.stdout)


def pressure_at_load(h5, load):
    """Largest contact pressure of both bearings when the dummy-mass load m*a is `load` [N]:
    the median of the samples within 2 % of it (the run's own load-pressure relation)."""
    import h5py  # Debian python3-h5py
    import numpy as np
    with h5py.File(h5, "r") as f:
        s = f["signals"]
        a = np.asarray(s["shaft.acceleration.z"][:], dtype=float)
        p = np.max([np.asarray(s[k][:], dtype=float) for k in s.keys()
                    if ".max_pressure." in k], axis=0)
    mass = 1.55  # moving mass of every unit [kg] (dummy 1.25 + shaft 0.3)
    force = mass * a
    best = 0.0
    for target in (load, -load):
        near = np.abs(force - target) < 0.02 * abs(target)
        if np.count_nonzero(near) >= 5:
            best = max(best, float(np.median(p[near])))
        else:  # beyond the record's range: the largest pressure seen at a load that far out
            side = force >= target if target > 0 else force <= target
            if np.count_nonzero(side):
                best = max(best, float(np.max(p[side])))
    return best, float(np.max(p))


def tables(args):
    skip = "0.2 s"  # after the 0.15 s start window (3/20 Hz) and a settling time
    rows2, rows3 = {}, {}
    with tempfile.TemporaryDirectory(prefix="esa_campaign_") as work:
        for unit in UNITS:
            rows2[unit], rows3[unit] = [], []
            for psd in PSD_G2HZ:
                what, text = random_case(unit, psd, f"{args.duration} s")
                h5 = run(text, work, case_name(unit, what))
                j = analyze_json(h5, "--signal", "shaft.acceleration.z", "--stats", "--miles",
                                 "--from", skip)
                m = j["miles"]
                rows2[unit].append((100 * j["statistics"]["share_beyond_3_sigma"],
                                    100 * m["share_beyond_3_sigma"], j["statistics"]))
                p3, peak = pressure_at_load(h5, 1.55 * m["three_sigma"])
                rows3[unit].append((p3 / 1e6, peak / 1e6))
                sigma = j["statistics"]["standard_deviation"] / G
                print(f"#{unit} {psd:g} g^2/Hz: sigma {sigma:.3g} g, "
                      f"Miles {m['sigma'] / G:.3g} g (f_n {m['natural_frequency']:.1f} Hz, "
                      f"Q {m['q']:.3g}), kurtosis {j['statistics']['kurtosis']:.3g}",
                      file=sys.stderr)
    print(f"\nTable 2: output acceleration samples beyond 3 sigma [%], Miles' sigma "
          f"({args.duration} s runs; sample-sigma share in brackets)")
    print(f"{'unit':<10}" + "".join(f"{g:>20} grms" for g in GRMS))
    for unit in UNITS:
        ours = "".join(f"{m:>9.2f} ({s:4.2f}) /{p:5.2f}" for (s, m, _), p in
                       zip(rows2[unit], PAPER_TABLE2[unit]))
        print(f"#{unit:<9}{ours}   (ours (sample) / paper)")
    print("\nTable 3: max Hertz pressure [MPa], ours / paper")
    print(f"{'unit':<14}" + "".join(f"{g:>14} grms" for g in GRMS))
    for unit in UNITS:
        for k, key in ((0, "3s"), (1, "peak")):
            ours = "".join(f"{row[k]:>9.0f} /{p:5.0f}" for row, p in
                           zip(rows3[unit], PAPER_TABLE3[unit][key]))
            print(f"#{unit:<4}{key:<9}{ours}")


def causes(args):
    """Each difference from the paper, reproduced by a run (or analysis) that changes only the
    cause named for it. Prints what changed and the Table 2 / 3 figure before and after."""
    skip = "0.2 s"
    d = f"{args.duration} s"

    def stats(h5, *extra):
        j = analyze_json(h5, "--signal", "shaft.acceleration.z", "--stats", "--miles", "--from",
                         skip, *extra)
        return j

    with tempfile.TemporaryDirectory(prefix="esa_causes_") as work:
        # 1. Statistical scatter of a finite record: the share beyond 3 sigma counts a few
        #    dozen bursts of the narrow-band response per 10 s; only the seed changes.
        print("1. #22, 2.2 grms: record-to-record scatter (seed only)")
        _, base = random_case("22", 0.0025, d)
        shares = []
        for seed in range(1, 6):
            h5 = run(edited(base, "seed = 1", f"seed = {seed}"), work, f"seed{seed}")
            j = stats(h5)
            shares.append(100 * j["miles"]["share_beyond_3_sigma"])
            print(f"   seed {seed}: {shares[-1]:.2f} % beyond 3 Miles sigma "
                  f"(sample sigma: {100 * j['statistics']['share_beyond_3_sigma']:.2f} %)")
        mean = sum(shares) / len(shares)
        spread = math.sqrt(sum((s - mean) ** 2 for s in shares) / (len(shares) - 1))
        print(f"   mean {mean:.2f} %, standard deviation {spread:.2f} pp; paper 0.57 %")
        # 2. The Q put into Miles' formula: the paper used Q measured at a low level; a Q
        #    lower than the response's raises the share (Gaussian: 2 Phi(-3 sqrt(Q_M/Q))).
        print("2. #22, 2.2 grms: Miles' Q only (same run, seed 1)")
        h5 = run(base, work, "q")
        q = stats(h5)["miles"]["q"]
        for factor in (1.0, 0.93, 0.85):
            j = stats(h5, "--q", f"{factor * q:.4g}")
            print(f"   Miles Q = {factor * q:.3g} ({factor:.2f} x the model's): "
                  f"{100 * j['miles']['share_beyond_3_sigma']:.2f} % beyond 3 Miles sigma")
        # 3. Hard pair at 6.3 / 8.9 grms: our pair gaps (kurtosis > 3, heavy tails); the paper's
        #    unit was stiffer than its 13 deg / 160 N model ("the preload magnitude might be
        #    higher than expected"). Only the preload changes.
        print("3. #22, 8.9 grms: bearing preload only")
        for preload in ("160 N", "250 N", "400 N"):
            _, text = random_case("22", 0.04, d)
            text = text.replace('preload = "160 N"', f'preload = "{preload}"')
            j = stats(run(text, work, "preload" + preload.split()[0]))
            print(f"   preload {preload}: {100 * j['miles']['share_beyond_3_sigma']:.2f} % beyond "
                  f"3 Miles sigma, kurtosis {j['statistics']['kurtosis']:.3g} "
                  f"(paper 0.29 %, Gaussian-looking)")
        # 4. Soft #3 at 8.9 grms: the paper names friction at the Belleville washers for its
        #    gapping hysteresis (entry ~50 N, exit ~20 N: 2 F_c = 30 N). Only friction changes.
        print("4. #3, 8.9 grms: preload-spring friction only")
        for friction in (None, "15 N"):
            _, text = random_case("3", 0.04, d)
            if friction:
                text = edited(text, 'preload = "20 N"',
                              f'preload = "20 N"\nfriction_force = "{friction}"\n'
                              f'friction_law = "dahl"\nfriction_stiffness = "15 N/um"')
            j = stats(run(text, work, "friction" + (friction or "0").split()[0]))
            share = 100 * j["miles"]["share_beyond_3_sigma"]
            print(f"   friction {friction or 'none'}: {share:.2f} "
                  f"% beyond 3 Miles sigma, skewness {j['statistics']['skewness']:.3g} "
                  f"(paper 5.51 %)")
        # 5. Soft #3 at 8.9 grms: the snubber (gap assumed 100 um; the paper gives none).
        print("5. #3, 8.9 grms: snubber gap only")
        for gap in ("100 um", "60 um", "30 um", "150 um"):
            _, text = random_case("3", 0.04, d)
            text = edited(text, 'gap = "100 um"', f'gap = "{gap}"')
            j = stats(run(text, work, "gap" + gap.split()[0]))
            print(f"   gap {gap}: {100 * j['miles']['share_beyond_3_sigma']:.2f} % beyond 3 Miles "
                  f"sigma, kurtosis {j['statistics']['kurtosis']:.3g} (paper 5.51 %)")
            if gap == "100 um":
                h5_gap100 = run(text, work, "gap100q")
        # 6. Soft #3 at 8.9 grms: the Q in Miles' formula (the paper's low-level Q of unit #3).
        print("6. #3, 8.9 grms: Miles' Q only (same run)")
        q = stats(h5_gap100)["miles"]["q"]
        for factor in (1.0, 0.8, 0.6):
            j = stats(h5_gap100, "--q", f"{factor * q:.4g}")
            print(f"   Miles Q = {factor * q:.3g} ({factor:.2f} x the model's): "
                  f"{100 * j['miles']['share_beyond_3_sigma']:.2f} % beyond 3 Miles sigma "
                  f"(paper 5.51 %)")


def sweeps(args):
    figure_data = []
    with tempfile.TemporaryDirectory(prefix="esa_sweeps_") as work:
        for unit in args.units:
            for a in UNITS[unit]["sweeps_g"]:
                for up in (True, False):
                    what, text = sweep_case(unit, a, up, tuple(args.band), args.rate)
                    h5 = run(text, work, case_name(unit, what))
                    j = analyze_json(h5, "--signal", "shaft.acceleration.z", "--sweep-response")
                    j["label"] = f"#{unit} {a:g} g {'up' if up else 'down'}"
                    res = ", ".join(f"{r['frequency']:.1f} Hz |H| {r['peak']:.3g} Q {r['q']:.3g}"
                                    for r in j["resonances"])
                    jumps = ", ".join(f"{x['frequency']:.1f} Hz "
                                      f"{x['from'] / G:.3g}->{x['to'] / G:.3g} g"
                                      for x in j["jumps"])
                    print(f"{j['label']:<18} resonances: {res or '-'}; jumps: {jumps or '-'}")
                    path = os.path.join(args.output, case_name(unit, what) + ".json")
                    os.makedirs(args.output, exist_ok=True)
                    with open(path, "w", encoding="utf-8") as f:
                        json.dump(j, f)
                    figure_data.append(path)
    sys.path.insert(0, os.path.join(ROOT, "python"))
    import raceway_report  # noqa: E402  (python/raceway_report.py: draw_sweep_response)
    import matplotlib.pyplot as plt  # noqa: E402
    fig_args = argparse.Namespace(width=1000, height=700, dpi=100)
    for unit in args.units:
        paths = [p for p in figure_data if os.path.basename(p).startswith(f"unit{unit}_")]
        data = raceway_report.sweep_response_figure_data(
            paths, f"ESA unit #{unit}: shaft acceleration, up and down sweeps")
        fig = raceway_report.draw_sweep_response(data, fig_args)
        fig.suptitle(data["title"])
        out = os.path.join(args.output, f"unit{unit}_sweeps.png")
        fig.savefig(out, dpi=100)
        plt.close(fig)
        print(out)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--write-cases", action="store_true")
    parser.add_argument("--tables", action="store_true")
    parser.add_argument("--sweeps", action="store_true")
    parser.add_argument("--causes", action="store_true")
    parser.add_argument("--check-cases", action="store_true")
    parser.add_argument("--duration", type=float, default=10.0, help="random runs [s]")
    parser.add_argument("--band", type=float, nargs=2, default=[20.0, 2000.0],
                        help="sweep band [Hz] (the paper's: 20 2000)")
    parser.add_argument("--rate", type=float, default=2.0, help="sweep rate [octave/min]")
    parser.add_argument("--units", nargs="+", default=list(UNITS), choices=list(UNITS))
    parser.add_argument("--output", default="esa_sweeps", help="sweep JSON and figures")
    args = parser.parse_args(argv)
    if args.check_cases:
        return check_cases()
    if not (args.write_cases or args.tables or args.sweeps or args.causes):
        parser.error("choose --write-cases, --tables, --sweeps or --causes")
    if args.write_cases:
        write_cases()
    if args.tables:
        tables(args)
    if args.sweeps:
        sweeps(args)
    if args.causes:
        causes(args)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
