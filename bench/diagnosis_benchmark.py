#!/usr/bin/python3
"""Run `raceway diagnose` over a folder of CWRU-named records and print the confusion table.

Records are named like the CWRU bearing data set's: IR… (inner race), OR… (outer race), B…
(ball = `element`), Normal… (healthy = `none`). Each .mat holds X###_DE_time (drive-end
accelerometer) and usually X###RPM; records without an RPM variable are run at --default-speed.
The CWRU 12 kHz fault records are sampled at 12 kHz, the normal baselines at 48 kHz
(--normal-rate). Per-record verdicts, then the confusion table and per-class accuracy.

    /usr/bin/python3 bench/diagnosis_benchmark.py ../shared/data/cwru [--raceway build/bin/raceway]
        [--bearing "SKF 6205-2RS JEM"] [--json] [-- extra raceway diagnose options]
"""
import argparse
import json
import pathlib
import subprocess
import sys

import scipy.io

CLASSES = ["inner", "outer", "element", "none"]
VERDICTS = ["inner", "outer", "element", "cage", "none"]


def expected_class(name):
    upper = name.upper()
    if upper.startswith("IR"):
        return "inner"
    if upper.startswith("OR"):
        return "outer"
    if upper.startswith("B"):
        return "element"
    if upper.startswith("NORMAL"):
        return "none"
    return None


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folder")
    root = pathlib.Path(__file__).resolve().parent.parent
    parser.add_argument("--raceway", default=str(root / "build" / "bin" / "raceway"))
    parser.add_argument("--bearing", default="SKF 6205-2RS JEM")
    parser.add_argument("--fault-rate", default="12 kHz")
    parser.add_argument("--normal-rate", default="48 kHz")
    parser.add_argument("--default-speed", default="1797 rpm")
    parser.add_argument("--json", action="store_true", help="print the results as JSON")
    parser.add_argument("extra", nargs="*", help="options passed on to raceway diagnose")
    args = parser.parse_args()

    records = []
    for path in sorted(pathlib.Path(args.folder).glob("*.mat")):
        truth = expected_class(path.stem)
        if truth is None:
            continue
        variables = scipy.io.whosmat(str(path))
        signal = next((n for n, _, _ in variables if n.endswith("_DE_time")), None)
        if signal is None:
            print(f"{path.name}: no *_DE_time variable, skipped", file=sys.stderr)
            continue
        has_rpm = any(n.endswith("RPM") for n, _, _ in variables)
        rate = args.normal_rate if truth == "none" else args.fault_rate
        command = [args.raceway, "diagnose", str(path), "--signal", signal, "--sample-rate", rate,
                   "--bearing", args.bearing, "--json"] + args.extra
        if not has_rpm:
            command += ["--speed", args.default_speed]
        run = subprocess.run(command, capture_output=True, text=True)
        if run.returncode != 0:
            print(f"{path.name}: raceway diagnose failed: {run.stderr.strip()}", file=sys.stderr)
            continue
        result = json.loads(run.stdout)
        best = result["families"][0]
        records.append({"record": path.name, "expected": truth, "verdict": result["verdict"],
                        "best_family": best["family"], "best_score_db": best["score_db"],
                        "band": result["band"]["source"], "shaft_hz": result["shaft_hz"]})

    confusion = {t: {v: 0 for v in VERDICTS} for t in CLASSES}
    for r in records:
        confusion[r["expected"]][r["verdict"]] += 1
    accuracy = {t: (confusion[t][t], sum(confusion[t].values())) for t in CLASSES}
    if args.json:
        json.dump({"records": records, "confusion": confusion,
                   "accuracy": {t: {"right": a, "of": n} for t, (a, n) in accuracy.items()}},
                  sys.stdout, indent=2)
        print()
        return 0
    print(f"{'record':<18} {'expected':<8} {'verdict':<8} {'best family':<12} {'score dB':>8}  band")
    for r in records:
        mark = "" if r["verdict"] == r["expected"] else "  <- wrong"
        score = "-" if r["best_score_db"] is None else f"{r['best_score_db']:.1f}"
        print(f"{r['record']:<18} {r['expected']:<8} {r['verdict']:<8} {r['best_family']:<12} "
              f"{score:>8}  {r['band']}{mark}")
    print()
    print("confusion (rows: expected, columns: verdict)")
    print(f"{'':<8}" + "".join(f"{v:>9}" for v in VERDICTS))
    for t in CLASSES:
        print(f"{t:<8}" + "".join(f"{confusion[t][v]:>9}" for v in VERDICTS))
    print()
    for t in CLASSES:
        right, total = accuracy[t]
        if total:
            print(f"{t:<8} {right}/{total}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
