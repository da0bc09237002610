#!/usr/bin/python3
"""Plot a Raceway sweep dataset: every output against every numeric swept parameter.

    /usr/bin/python3 python/raceway_sweep_plot.py DATASET.h5 -o DIR [--width 1000 --height 600
        --dpi 100] [--log-x auto|on|off] [--log-y auto|on|off]

writes DIR/<output>_vs_<parameter>.png and .svg for each output and each numeric parameter, and
DIR/index.html linking them with the dataset summary (docs/dataset.md). How the points are drawn:

- grid-like sweeps (each combination of the other swept values has two or more cases): one curve
  per combination of the other axes, sorted along the parameter, the legend naming the other
  axes (by their label when the sweep gives one, e.g. fault=inner);
- random / Latin-hypercube / zip sweeps (no such repeats): one marker per case, coloured by the
  first label column if there is one.

Axes that always change together (zipped keys, or a label that names the values of a parameter)
are treated as one: they are not a separate curve family, and only the first of them gets a
figure. Only cases that ran and succeeded (status 1) with a finite output are drawn. Parameters
keep the unit they were written in (e.g. rpm), speeds given in rad/s are shown in rpm, and SI
units get the prefix that suits the data (um, mm/s^2, kN ...).

Every PNG is exactly WIDTH x HEIGHT pixels (figure WIDTH/DPI x HEIGHT/DPI inches, saved at DPI
without bbox_inches="tight"), as in python/raceway_report.py. Needs numpy, h5py, matplotlib.
Exit codes: 0 done, 2 the dataset cannot be read or has nothing to plot.
"""

import argparse
import html
import io
import math
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import raceway_dataset  # noqa: E402

PREFIXES = {-4: "p", -3: "n", -2: "\u00b5", -1: "m", 0: "", 1: "k", 2: "M", 3: "G"}
MAX_LEGEND_ENTRIES = 16


# Units that take an SI prefix on an axis (others, e.g. rpm, deg, are shown as they are).
SI_UNITS = {"m", "m/s", "m/s^2", "N", "Pa", "N*m", "N/m", "N*s/m", "s", "Hz", "kg", "rad", "W", "J"}


def scale(unit, values):
    """(factor, unit with SI prefix) that puts the largest |value| in [1, 1000)."""
    if unit in ("", "1", None):
        return 1.0, "" if unit is None else unit
    if unit not in SI_UNITS:
        return 1.0, unit
    finite = np.asarray(values, dtype=float)
    finite = finite[np.isfinite(finite)]
    peak = float(np.max(np.abs(finite))) if finite.size else 0.0
    if peak == 0.0:
        return 1.0, unit
    k = max(min(int(math.floor(math.log10(peak) / 3.0)), 3), -4)
    return 10.0 ** (-3 * k), PREFIXES[k] + unit


def display(key, unit, values):
    """(factor, unit) for showing a parameter: rotational speeds in rpm, else SI with prefix."""
    if unit == "rad/s" and "speed" in key:
        return 60.0 / (2.0 * math.pi), "rpm"
    return scale(unit, values)


def axis_label(name, unit):
    return f"{name} [{unit}]" if unit not in ("", "1", None) else name


def figure_id(output, parameter):
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", f"{output}_vs_{parameter}").strip("_")


def codes(values):
    """Integer codes of the distinct values of a column (numbers or strings)."""
    keys = [repr(v) if not isinstance(v, str) else v for v in values]
    table = {}
    return np.array([table.setdefault(k, len(table)) for k in keys], dtype=np.int64)


def tied(a, b):
    """True when two coded columns determine each other (same partition of the cases)."""
    pairs = set(zip(a.tolist(), b.tolist()))
    return len(pairs) == len(set(a.tolist())) == len(set(b.tolist()))


class Factor:
    """A column that splits the cases: a label or a swept parameter."""

    def __init__(self, name, values, kind):
        self.name = name
        self.values = values
        self.kind = kind  # "label" or "parameter"
        self.codes = codes(values)

    def text(self, i, d):
        v = self.values[i]
        if self.kind == "parameter" and self.values.dtype != object:
            unit = d["units"].get(f"parameters/{self.name}", "")
            factor, shown = display(self.name, unit, self.values)
            return f"{self.name} = {v * factor:.4g}" + (f" {shown}" if shown else "")
        return f"{self.name} = {v}"


def factors(d):
    """Labels first (they read better in a legend), then parameters; tied duplicates dropped."""
    out = []
    for name, values in d["labels"].items():
        out.append(Factor(name, np.asarray(values, dtype=object), "label"))
    for name, values in d["parameters"].items():
        out.append(Factor(name, values, "parameter"))
    kept = []
    for f in out:
        if all(not tied(f.codes, k.codes) for k in kept):
            kept.append(f)
    return out, kept


def new_figure(args):
    fig, ax = plt.subplots(
        figsize=(args.width / args.dpi, args.height / args.dpi), dpi=args.dpi, layout="constrained"
    )
    return fig, ax


def use_log(choice, x):
    """Logarithmic axis: "on" (if every value is positive), "off", or "auto": positive values
    spanning more than a factor 100."""
    if choice == "on":
        return bool(np.all(x > 0))
    if choice == "off":
        return False
    positive = x[np.isfinite(x) & (x > 0)]
    return positive.size == x[np.isfinite(x)].size and positive.size > 2 and (
        positive.max() / positive.min() > 100.0
    )


def plot_one(args, d, output, parameter, all_factors, kept, ok):
    """Draw output against parameter; returns the figure id or None when nothing is drawn."""
    y_all = np.asarray(d["outputs"][output], dtype=float)
    x_all = np.asarray(d["parameters"][parameter], dtype=float)
    mask = ok & np.isfinite(y_all) & np.isfinite(x_all)
    if not np.any(mask):
        return None
    p_unit = d["units"].get(f"parameters/{parameter}", "")
    y_unit = d["units"].get(f"outputs/{output}", "")
    x_factor, x_shown = display(parameter, p_unit, x_all[mask])
    y_factor, y_shown = scale(y_unit, y_all[mask])
    x = x_all * x_factor
    y = y_all * y_factor

    p_codes = codes(list(x_all))
    # The other axes that vary among the drawn cases split them into curves; one that splits
    # them no further than those before it (e.g. a defect table named by two labels) is left out.
    drawn = np.flatnonzero(mask)
    others = []
    partition = [()] * len(x_all)
    for f in kept:
        if tied(f.codes, p_codes):
            continue
        refined = [prev + (int(c),) for prev, c in zip(partition, f.codes)]
        if len({refined[i] for i in drawn}) > len({partition[i] for i in drawn}):
            others.append(f)
            partition = refined
    # Group the cases by the values of the other axes.
    group_of = {}
    for i in np.flatnonzero(mask):
        group_of.setdefault(tuple(int(f.codes[i]) for f in others), []).append(i)
    groups = list(group_of.values())
    curves = bool(groups) and np.median([len(g) for g in groups]) >= 2

    fig, ax = new_figure(args)
    if curves:
        cmap = plt.get_cmap("viridis" if len(groups) > 10 else "tab10")
        for n, members in enumerate(groups):
            members = sorted(members, key=lambda i: x[i])
            label = ", ".join(f.text(members[0], d) for f in others) or None
            colour = cmap(n / max(len(groups) - 1, 1)) if len(groups) > 10 else cmap(n % 10)
            ax.plot(
                x[members], y[members], marker="o", markersize=3, linewidth=1.2,
                color=colour, label=label,
            )
    else:
        colour_by = next((f for f in all_factors if f.kind == "label"), None)
        if colour_by is None:
            ax.plot(x[mask], y[mask], linestyle="none", marker="o", markersize=4)
        else:
            for code in sorted(set(colour_by.codes[mask].tolist())):
                members = np.flatnonzero(mask & (colour_by.codes == code))
                ax.plot(
                    x[members], y[members], linestyle="none", marker="o", markersize=4,
                    label=f"{colour_by.name} = {colour_by.values[members[0]]}",
                )
    if use_log(args.log_x, x[mask]):
        ax.set_xscale("log")
    if use_log(args.log_y, y[mask]):
        ax.set_yscale("log")
    ax.set_xlabel(axis_label(parameter, x_shown))
    ax.set_ylabel(axis_label(output, y_shown))
    description = d["descriptions"].get(f"outputs/{output}", "")
    title = f"{output} vs {parameter}"
    if description:
        title += f"\n{description}"
    ax.set_title(title, fontsize=11)
    ax.grid(True, alpha=0.3)
    handles, _ = ax.get_legend_handles_labels()
    if handles and len(handles) <= MAX_LEGEND_ENTRIES:
        ax.legend(fontsize=8, ncol=2 if len(handles) > 6 else 1)
    skipped = int(np.sum(~mask))
    if skipped:
        ax.text(
            0.99, 0.01, f"{skipped} case(s) not shown (not run, failed or NaN)",
            transform=ax.transAxes, ha="right", va="bottom", fontsize=8, color="gray",
        )
    fid = figure_id(output, parameter)
    fig.savefig(os.path.join(args.output, fid + ".png"), dpi=args.dpi)
    fig.savefig(os.path.join(args.output, fid + ".svg"))
    plt.close(fig)
    return fid


def write_index(args, d, figures):
    text = io.StringIO()
    raceway_dataset.summary(d, out=text)
    title = f"Raceway sweep: {d['attrs'].get('sweep_path', args.dataset)}"
    lines = [
        "<!DOCTYPE html>",
        '<html lang="en"><head><meta charset="utf-8">',
        f"<title>{html.escape(title)}</title>",
        "<style>body{font-family:sans-serif;margin:2em}img{max-width:100%}"
        "pre{background:#f4f4f4;padding:1em}</style></head><body>",
        f"<h1>{html.escape(title)}</h1>",
        f"<p>Dataset <code>{html.escape(os.path.abspath(args.dataset))}</code></p>",
        f"<pre>{html.escape(text.getvalue())}</pre>",
    ]
    for output, items in figures.items():
        lines.append(f"<h2>{html.escape(output)}</h2>")
        for fid, parameter in items:
            lines.append(
                f'<figure><img src="{html.escape(fid)}.png" alt="{html.escape(output)} vs '
                f'{html.escape(parameter)}"><figcaption>{html.escape(output)} vs '
                f'{html.escape(parameter)} (<a href="{html.escape(fid)}.svg">SVG</a>)'
                "</figcaption></figure>"
            )
    lines.append("</body></html>")
    with open(os.path.join(args.output, "index.html"), "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")


def main(argv=None):
    parser = argparse.ArgumentParser(description="Plot the outputs of a Raceway sweep dataset.")
    parser.add_argument("dataset", help="HDF5 file written by `raceway sweep`")
    parser.add_argument("-o", "--output", required=True, help="directory for PNG, SVG, index.html")
    parser.add_argument("--width", type=int, default=1000, help="PNG width [px]")
    parser.add_argument("--height", type=int, default=600, help="PNG height [px]")
    parser.add_argument("--dpi", type=int, default=100)
    parser.add_argument("--log-x", choices=("auto", "on", "off"), default="auto",
                        help="logarithmic parameter axis (auto: positive and spanning > 100x)")
    parser.add_argument("--log-y", choices=("auto", "on", "off"), default="auto",
                        help="logarithmic output axis (auto: positive and spanning > 100x)")
    args = parser.parse_args(argv)
    plt.rcParams.update({"svg.fonttype": "none"})  # SVG text stays text (searchable, editable)
    try:
        d = raceway_dataset.load(args.dataset, signals=False)
    except (OSError, KeyError) as error:
        print(f"raceway_sweep_plot: cannot read {args.dataset}: {error}", file=sys.stderr)
        return 2
    try:
        n = raceway_dataset.case_count(d)
        status = d["status"] if d["status"] is not None else np.ones(n, dtype=np.int8)
        ok = np.asarray(status) == 1
        all_factors, kept = factors(d)
        # Numeric parameters that vary (a one-valued axis, e.g. a fixed duration, is no axis).
        numeric = [
            f
            for f in kept
            if f.kind == "parameter" and f.values.dtype != object and len(set(f.codes)) > 1
        ]
        # A numeric parameter tied to a kept label is still worth a figure: plot against it.
        for f in all_factors:
            if (
                f.kind == "parameter"
                and f.values.dtype != object
                and len(set(f.codes)) > 1
                and f not in numeric
            ):
                if all(not tied(f.codes, g.codes) for g in numeric):
                    numeric.append(f)
        if not d["outputs"] or not numeric:
            print(
                f"raceway_sweep_plot: {args.dataset} has no outputs or no numeric swept "
                "parameter to plot against",
                file=sys.stderr,
            )
            return 2
        os.makedirs(args.output, exist_ok=True)
        figures = {}
        for output in d["outputs"]:
            for f in numeric:
                fid = plot_one(args, d, output, f.name, all_factors, kept, ok)
                if fid is not None:
                    figures.setdefault(output, []).append((fid, f.name))
        write_index(args, d, figures)
        count = sum(len(v) for v in figures.values())
        print(f"raceway_sweep_plot: {count} figure(s) in {args.output}/index.html")
    finally:
        d["file"].close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
