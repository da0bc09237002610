"""Read a Raceway sweep dataset (`raceway sweep SWEEP.toml -o DATASET.h5`, docs/dataset.md).

The one reader of dataset files: `raceway.Dataset` (docs/python.md), the sweep plots of
`raceway report` (python/raceway_sweep_plot.py) and the command-line summary
(python/raceway_dataset.py) all use it. Pure Python: it works without the compiled module.

    from raceway import dataset
    d = dataset.load("dataset.h5")
    d["parameters"]["body[0].speed.speed"]   # float64 [cases], unit in d["units"] (e.g. rpm)
    d["labels"]["fault"]                      # str [cases]
    d["outputs"]["x_p2p"]                     # float64 [cases], NaN where not run / failed
    d["signals"]["housing.acceleration.x"]    # float64 [cases, samples]
    d["status"]                               # int8 [cases]: 0 not run, 1 ok, 2 failed

From the shell:

    /usr/bin/python3 python/raceway_dataset.py DATASET.h5 --summary   (or python3 -m raceway.dataset)
    /usr/bin/python3 python/raceway_dataset.py DATASET.h5 --csv cases.csv

Needs only the standard library, numpy and h5py (Debian python3-h5py).
"""

import argparse
import csv
import math
import sys

import h5py
import numpy as np

STATUS_NAMES = {0: "not run", 1: "ok", 2: "failed"}

# Fault-family label values: the vocabulary of `raceway analyze`, `raceway freq` and the report
# data (docs/analysis.md). Datasets written before it called the element family "ball"; a label
# column made only of these words is read with the new spelling (d["label_renames"] says which).
FAULT_LABELS = {"healthy", "inner", "outer", "element", "cage", "shaft"}
OLD_FAULT_LABELS = {"ball": "element"}


def _text(value):
    """An HDF5 string attribute or element as str (h5py gives bytes for fixed-length strings)."""
    if isinstance(value, bytes):
        return value.decode("utf-8", "replace")
    if isinstance(value, np.ndarray) and value.shape == ():
        return _text(value[()])
    if isinstance(value, np.generic):
        return value.item()
    return value


def _read(dataset):
    """A dataset as a numpy array; variable-length strings become an array of str."""
    if h5py.check_string_dtype(dataset.dtype) is not None:
        return np.array(dataset.asstr()[()], dtype=object)
    return dataset[()]


def _attrs(obj):
    return {name: _text(obj.attrs[name]) for name in obj.attrs}


def _group(h5, name, out, signals=True):
    """Read every dataset of group `name` into out[name] (a dict keyed by dataset name)."""
    arrays = {}
    if name in h5:
        for key, dataset in h5[name].items():
            if not isinstance(dataset, h5py.Dataset):
                continue
            for attr, value in _attrs(dataset).items():
                if attr == "unit":
                    out["units"][f"{name}/{key}"] = value
                elif attr == "description":
                    out["descriptions"][f"{name}/{key}"] = value
                elif attr == "sample_rate":
                    out["sample_rates"][key] = float(value)
            if name == "signals" and not signals:
                arrays[key] = dataset  # left open: see load(signals=False)
                continue
            arrays[key] = _read(dataset)
    out[name] = arrays


def _fault_labels_renamed(values):
    """The column with old fault-family spellings replaced, or None when it is no fault-family
    column (some value outside FAULT_LABELS and OLD_FAULT_LABELS) or has no old spelling."""
    distinct = set(str(v) for v in values)
    vocabulary = FAULT_LABELS | OLD_FAULT_LABELS.keys()
    if not distinct & OLD_FAULT_LABELS.keys() or not distinct <= vocabulary:
        return None
    return np.array([OLD_FAULT_LABELS.get(str(v), v) for v in values], dtype=object)


def load(path, signals=True):
    """Read a dataset file into a dict.

    Keys: "attrs" (root attributes: program_version, sweep_path, sweep_text, base_case_text,
    case_count, cases_done, cases_failed, complete, status, combination), "parameters", "labels",
    "outputs", "signals" (each a dict name -> numpy array, one entry per case along axis 0),
    "status", "message", "wall_seconds", "case_text" (per case, from /cases), "units"
    ("parameters/<key>" or "outputs/<name>" or "signals/<name>" -> unit string), "descriptions",
    "sample_rates" (signal name -> Hz), "label_renames" (label column -> {old: new} for
    fault-family labels read with today's spelling, e.g. "ball" -> "element"). With signals=False
    the signals are not read into memory: "signals" then holds the open h5py datasets and "file"
    the open h5py.File (close it yourself).
    """
    h5 = h5py.File(path, "r")
    try:
        out = {"attrs": _attrs(h5), "units": {}, "descriptions": {}, "sample_rates": {}}
        for name in ("parameters", "labels", "outputs", "signals"):
            _group(h5, name, out, signals=signals)
        out["label_renames"] = {}
        for name, values in out["labels"].items():
            renamed = _fault_labels_renamed(values)
            if renamed is not None:
                old = sorted(set(str(v) for v in values) & OLD_FAULT_LABELS.keys())
                out["label_renames"][name] = {k: OLD_FAULT_LABELS[k] for k in old}
                out["labels"][name] = renamed
        cases = h5["cases"] if "cases" in h5 else {}
        for name in ("status", "message", "wall_seconds", "case_text"):
            out[name] = _read(cases[name]) if name in cases else None
        if not signals:
            out["file"] = h5
    finally:
        if signals:
            h5.close()
    return out


def case_count(d):
    count = d["attrs"].get("case_count")
    if count is not None:
        return int(count)
    return len(d["status"]) if d["status"] is not None else 0


def _describe_values(values, unit=""):
    """Short text for a parameter column: numeric range or distinct values."""
    suffix = f" {unit}" if unit not in ("", None, "1") else ""
    if values.dtype == object:
        distinct = sorted(set(str(v) for v in values))
        short = [v if len(v) <= 60 else v[:57] + "..." for v in distinct[:4]]
        shown = " | ".join(short) + (" | ..." if len(distinct) > 4 else "")
        return f"{len(distinct)} distinct: {shown}"
    finite = values[np.isfinite(values)]
    if finite.size == 0:
        return "no finite values"
    distinct = np.unique(finite)
    if distinct.size <= 6:
        return f"{distinct.size} values: " + ", ".join(f"{v:.6g}" for v in distinct) + suffix
    return f"{distinct.size} values in [{finite.min():.6g}, {finite.max():.6g}]{suffix}"


def summary(d, out=sys.stdout):
    """Print what is in the dataset: counts, parameters, labels, outputs, signals, failures."""
    a = d["attrs"]
    n = case_count(d)
    status = d["status"] if d["status"] is not None else np.zeros(n, dtype=np.int8)
    counts = {k: int(np.sum(status == k)) for k in STATUS_NAMES}
    print(f"dataset: {a.get('sweep_path', '?')} ({a.get('program_version', '?')})", file=out)
    complete = "complete" if int(a.get("complete", 0)) else "INCOMPLETE (resume: rerun the sweep)"
    print(
        f"cases: {n} ({a.get('combination', '?')}), ok {counts[1]}, failed {counts[2]}, "
        f"not run {counts[0]}; {complete}; status: {a.get('status', '?')}",
        file=out,
    )
    if d["wall_seconds"] is not None and counts[1] + counts[2] > 0:
        ran = d["wall_seconds"][status != 0]
        print(f"wall time per case: mean {np.mean(ran):.3g} s, max {np.max(ran):.3g} s", file=out)
    for group in ("parameters", "labels", "outputs"):
        if not d[group]:
            continue
        print(f"{group}:", file=out)
        for key, values in d[group].items():
            unit = d["units"].get(f"{group}/{key}", "")
            if group == "outputs":
                finite = values[np.isfinite(values)]
                text = f"{finite.size}/{values.size} finite"
                if finite.size:
                    text += (
                        f", min {finite.min():.6g}, mean {finite.mean():.6g}, "
                        f"max {finite.max():.6g}"
                    )
                if unit not in ("", "1"):
                    text += f" [{unit}]"
                description = d["descriptions"].get(f"outputs/{key}")
                if description:
                    text += f"  ({description})"
            elif group == "labels":
                names, freq = np.unique(np.asarray(values, dtype=str), return_counts=True)
                text = ", ".join(f"{k} x{c}" for k, c in zip(names, freq))
                renames = d.get("label_renames", {}).get(key)
                if renames:
                    text += " (read from the old spelling " + ", ".join(
                        f"{old} -> {new}" for old, new in renames.items()) + ")"
            else:
                text = _describe_values(values, unit)
            print(f"  {key}: {text}", file=out)
    if d["signals"]:
        print("signals:", file=out)
        for key, values in d["signals"].items():
            rate = d["sample_rates"].get(key)
            unit = d["units"].get(f"signals/{key}", "")
            rate_text = f", {rate:g} Hz" if rate is not None and math.isfinite(rate) else ""
            unit_text = f" [{unit}]" if unit not in ("", "1") else ""
            print(f"  {key}: {' x '.join(str(s) for s in values.shape)}{rate_text}{unit_text}",
                  file=out)
    if counts[2] and d["message"] is not None:
        print("failed cases:", file=out)
        failed = np.flatnonzero(status == 2)
        for i in failed[:10]:
            print(f"  case {i}: {d['message'][i]}", file=out)
        if failed.size > 10:
            print(f"  ... and {failed.size - 10} more", file=out)


def write_csv(d, path):
    """One row per case: index, status, parameters, labels, outputs (signals are left out)."""
    n = case_count(d)
    columns = [("case", np.arange(n)), ("status", d["status"])]
    for group in ("parameters", "labels", "outputs"):
        for key, values in d[group].items():
            unit = d["units"].get(f"{group}/{key}", "")
            header = f"{key} [{unit}]" if unit not in ("", "1") else key
            columns.append((header, values))
    with open(path, "w", newline="", encoding="utf-8") as f:
        writer = csv.writer(f)
        writer.writerow([name for name, _ in columns])
        for i in range(n):
            row = []
            for _, values in columns:
                v = values[i] if values is not None else ""
                row.append(repr(float(v)) if isinstance(v, (float, np.floating)) else str(v))
            writer.writerow(row)


def main(argv=None):
    parser = argparse.ArgumentParser(description="Read a Raceway sweep dataset (docs/dataset.md).")
    parser.add_argument("dataset", help="the HDF5 file written by `raceway sweep`")
    parser.add_argument("--summary", action="store_true", help="print what the dataset holds")
    parser.add_argument("--csv", metavar="FILE", help="write one row per case (no signals)")
    args = parser.parse_args(argv)
    try:
        d = load(args.dataset, signals=False)
    except (OSError, KeyError) as error:
        print(f"raceway_dataset: cannot read {args.dataset}: {error}", file=sys.stderr)
        return 2
    try:
        if args.summary or not args.csv:
            summary(d)
        if args.csv:
            write_csv(d, args.csv)
    finally:
        d["file"].close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
