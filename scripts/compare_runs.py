#!/usr/bin/python3
"""Check that a change to Raceway leaves every shipped run example's results unchanged.

Runs each example in examples/ that has a [simulation] table with two `raceway` executables
(before and after the change) and compares the results files bit for bit: every dataset under
/channels (and any other numeric dataset), the natural-frequency and wave-passage attributes.
Text attributes that describe the program (version) or the configuration as resolved may differ
and are listed, not failed on.

    /usr/bin/python3 scripts/compare_runs.py --before OLD/bin/raceway --after build/bin/raceway

Exit code 0 when every example is bit-identical, 1 otherwise. `--duration` shortens each run
(default: the example's own duration).
"""
import argparse
import pathlib
import subprocess
import sys
import tempfile

import h5py
import numpy as np

ROOT = pathlib.Path(__file__).resolve().parent.parent
# Attributes allowed to differ: they describe the program or restate the configuration text.
DESCRIPTIVE = {"program_version", "resolved_config", "config_path", "wall_time"}


def run_examples():
    for path in sorted((ROOT / "examples").glob("*.toml")):
        text = path.read_text()
        if "[simulation]" in text and "[sweep]" not in text:
            yield path


def run(executable, case, output, duration):
    command = [executable, "run", str(case), "-o", str(output), "--quiet"]
    if duration:
        command += ["--duration", duration]
    subprocess.run(command, check=True, capture_output=True, text=True)


def datasets(group, prefix=""):
    out = {}
    for key, item in group.items():
        name = f"{prefix}/{key}"
        if isinstance(item, h5py.Dataset):
            out[name] = item
        else:
            out.update(datasets(item, name))
    return out


def same(a, b):
    a, b = np.asarray(a), np.asarray(b)
    if a.dtype.kind in "fc":
        return a.shape == b.shape and a.dtype == b.dtype and a.tobytes() == b.tobytes()
    return a.shape == b.shape and np.array_equal(a, b)


def compare(before, after):
    problems, notes = [], []
    with h5py.File(before, "r") as fa, h5py.File(after, "r") as fb:
        da, db = datasets(fa), datasets(fb)
        for name in sorted(set(da) | set(db)):
            if name not in da or name not in db:
                problems.append(f"dataset {name} only in {'after' if name in db else 'before'}")
            elif not same(da[name][()], db[name][()]):
                diff = ""
                if da[name].dtype.kind == "f" and da[name].shape == db[name].shape:
                    diff = f" (max |diff| {np.max(np.abs(da[name][()] - db[name][()])):.3g})"
                problems.append(f"dataset {name} differs{diff}")
            else:
                for key in set(da[name].attrs) | set(db[name].attrs):
                    if not same(da[name].attrs.get(key, ""), db[name].attrs.get(key, "")):
                        problems.append(f"attribute {name}@{key} differs")
        for key in sorted(set(fa.attrs) | set(fb.attrs)):
            va, vb = fa.attrs.get(key), fb.attrs.get(key)
            if va is not None and vb is not None and same(va, vb):
                continue
            (notes if key in DESCRIPTIVE else problems).append(f"root attribute {key} differs")
    return problems, notes


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--before", required=True, help="raceway executable before the change")
    parser.add_argument("--after", required=True, help="raceway executable after the change")
    parser.add_argument("--duration", default="", help='e.g. "0.1 s" (default: each example\'s)')
    args = parser.parse_args()
    failed = 0
    with tempfile.TemporaryDirectory() as tmp:
        for case in run_examples():
            a = pathlib.Path(tmp) / f"{case.stem}.before.h5"
            b = pathlib.Path(tmp) / f"{case.stem}.after.h5"
            try:
                run(args.before, case, a, args.duration)
            except subprocess.CalledProcessError as error:
                if error.returncode != 2:
                    raise
                # Exit 2 = bad input: an example of a feature the old executable lacks.
                print(f"{case.name:32s} new (the before executable cannot read it)")
                continue
            run(args.after, case, b, args.duration)
            problems, notes = compare(a, b)
            status = "identical" if not problems else "DIFFERENT"
            print(f"{case.name:32s} {status}" + (f"  (also differs: {', '.join(notes)})" if notes else ""))
            for p in problems[:20]:
                print(f"    {p}")
            failed += bool(problems)
    print(f"{failed} of the examples differ" if failed else "all examples bit-identical")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
