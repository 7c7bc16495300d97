#!/usr/bin/env python3
"""The figures of the paper's section IV-C from a run folder (gnuplot, as deploy/plot_plan.py):
each RUN_DIR/<run>/ holds flight.csv (every control period: truth, goal, command; columns in
docs/experiment.md) and run.json (plan, noise). Writes RUN_DIR/fig7-path.png ... fig12-*.png.

usage: figures.py RUN_DIR
"""
import csv
import json
import os
import subprocess
import sys
import tempfile

PLANS = ("compatibilized", "instant", "cosine")


def load_runs(run_dir):
    """{(plan, noise): rows} of every sub-folder with a flight.csv and a run.json."""
    runs = {}
    for name in sorted(os.listdir(run_dir)):
        folder = os.path.join(run_dir, name)
        csv_path, json_path = os.path.join(folder, "flight.csv"), os.path.join(folder, "run.json")
        if not (os.path.isfile(csv_path) and os.path.isfile(json_path)):
            continue
        with open(json_path, encoding="utf-8") as f:
            run = json.load(f)
        with open(csv_path, encoding="utf-8", newline="") as f:
            rows = [r for r in csv.DictReader(f) if r["scored"] == "1"]
        runs[(run["plan"], bool(run["noise"]))] = rows
    return runs


def write_columns(tmp, label, rows, columns):
    """A gnuplot data file of `columns` (expressions of a row) for `rows`; its path."""
    path = os.path.join(tmp, f"{label}.dat")
    with open(path, "w", encoding="utf-8") as f:
        for r in rows:
            f.write(" ".join(f"{c(r):.6g}" for c in columns) + "\n")
    return path


def number(name):
    return lambda r: float(r[name])


def plot(script, tmp, name):
    path = os.path.join(tmp, f"{name}.gp")
    with open(path, "w", encoding="utf-8") as f:
        f.write(script)
    subprocess.run(["gnuplot", path], check=True)


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    run_dir = sys.argv[1]
    runs = load_runs(run_dir)
    if not runs:
        print(f"{run_dir}: no run with flight.csv and run.json", file=sys.stderr)
        return 1
    tmp = tempfile.mkdtemp(prefix="helix-report-")
    term = "set terminal pngcairo size 1200,700 font ',10'\n"
    written = []

    # Fig. 7: the path, planned and flown (noise on).
    c, i = runs.get(("compatibilized", True)), runs.get(("instant", True))
    if c:
        series = [(write_columns(tmp, "plan", c, [number("e_goal"), number("n_goal"),
                                                  lambda r: -float(r["d_goal"])]),
                   "planned, compatibilized"),
                  (write_columns(tmp, "flown_c", c, [number("e"), number("n"),
                                                     lambda r: -float(r["d"])]),
                   "flown, compatibilized")]
        if i:
            series.append((write_columns(tmp, "flown_i", i, [number("e"), number("n"),
                                                             lambda r: -float(r["d"])]),
                           "flown, non-compatibilized (instant)"))
        out = os.path.join(run_dir, "fig7-path.png")
        plot(term + f"set output '{out}'\nset title 'Fig. 7: path (with noise; axes not to scale)'\n"
             "set xlabel 'East [m]'\nset ylabel 'North [m]'\nset zlabel 'altitude [m]'\n"
             "set view 60,30\nsplot " +
             ", ".join(f"'{p}' using 1:2:3 with lines lw 2 title '{t}'" for p, t in series) + "\n",
             tmp, "fig7")
        written.append(out)

    # Fig. 8: normalised local tracking errors (|x| - |x*|) / max|x*| of p, q and the turn rate.
    if c and i:
        panels = []
        for k, (col, label) in enumerate((("p", "p"), ("q", "q"), ("turn_rate", "turn rate"))):
            files = []
            for tag, rows in (("compatibilized", c), ("instant", i)):
                scale = max(abs(float(r[col + "_goal"])) for r in rows) or 1.0
                files.append((write_columns(tmp, f"e8_{col}_{tag}", rows, [
                    number("t"), lambda r, s=scale: (abs(float(r[col])) -
                                                     abs(float(r[col + "_goal"]))) / s]), tag))
            panels.append(f"set origin 0,{0.66 - 0.33 * k}\nset size 1,0.33\n"
                          f"set ylabel '{label}'\nplot " +
                          ", ".join(f"'{p}' using 1:2 with lines title '{t}'" for p, t in files))
        out = os.path.join(run_dir, "fig8-rate-errors.png")
        plot(term + f"set output '{out}'\nset multiplot title 'Fig. 8: normalised local tracking "
             "errors (|x| - |x*|) / max|x*| (with noise)'\nset xlabel 'time [s]'\n" +
             "\n".join(panels) + "\nunset multiplot\n", tmp, "fig8")
        written.append(out)

    # Figs. 9-10: turn rate goal vs flown; 11-12: load factor goal vs flown.
    for fig, noise, quantity, plans in ((9, True, "turn_rate", PLANS[:2]),
                                        (10, False, "turn_rate", PLANS[:2]),
                                        (11, True, "load_factor", PLANS),
                                        (12, False, "load_factor", PLANS)):
        series = []
        for plan in plans:
            rows = runs.get((plan, noise))
            if not rows:
                continue
            path = write_columns(tmp, f"f{fig}_{plan}", rows,
                                 [number("t"), number(quantity), number(quantity + "_goal")])
            series.append(f"'{path}' using 1:2 with lines title '{plan}, flown'")
            series.append(f"'{path}' using 1:3 with lines dt 2 title '{plan}, goal'")
        if not series:
            continue
        what = "yaw (turn) rate [rad/s]" if quantity == "turn_rate" else "load factor"
        name = "yaw-rate" if quantity == "turn_rate" else "load-factor"
        out = os.path.join(run_dir, f"fig{fig}-{name}-{'noise' if noise else 'quiet'}.png")
        plot(term + f"set output '{out}'\nset title 'Fig. {fig}: {what}, goal vs flown "
             f"({'with' if noise else 'without'} noise)'\nset xlabel 'time [s]'\n"
             f"set ylabel '{what}'\nset key outside right\nplot " + ", ".join(series) + "\n",
             tmp, f"fig{fig}")
        written.append(out)
    for w in written:
        print(f"wrote {w}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
