#!/usr/bin/python3
"""Figures of telecosim results (run with Debian's /usr/bin/python3, which sees
python3-matplotlib).

  plot.py response RUN.csv [RUN.csv ...] --axes luff,slew --out fig.png
      reference vs measured per axis (one line per run) and the commands
  plot.py bode BODE.csv --out bode.png
      closed-loop gain and phase per algorithm (from `telecosim freqresp`)
  plot.py convergence CONVERGENCE.csv [...] --out conv.png
      objective per evaluation and best so far (from `telecosim tune`)
  plot.py identification REPLAY.csv --out fit.png
      logged vs replayed positions, prior and identified twin, and their
      errors (from `telecosim identify`)

Run files are named <scenario>_<algorithm>.csv by `telecosim compare`; the
algorithm is taken from the name.
"""
import argparse
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        sys.exit(f"{path}: empty")
    names = [h.split(" [")[0] for h in rows[0]]
    columns = {n: [] for n in names}
    for r in rows[1:]:
        for n, v in zip(names, r):
            columns[n].append(float(v))
    return columns


def save(fig, args, default_title):
    fig.suptitle(args.title or default_title)
    fig.tight_layout()
    fig.savefig(args.out, dpi=110)
    print(f"wrote {args.out}")


def label(path):
    stem = os.path.splitext(os.path.basename(path))[0]
    names = {"pid": "PID", "fopid_p": "FOPID-P"}
    for algorithm in ("fopid_p", "pid"):
        if stem.endswith("_" + algorithm):
            return names[algorithm]
        for gains in ("tuned", "table1"):
            if stem.endswith(f"_{algorithm}_{gains}"):
                return f"{names[algorithm]} ({gains})"
    return stem


def response(args):
    runs = [(label(p), read(p)) for p in args.runs]
    axes = args.axes.split(",")
    fig, grid = plt.subplots(len(axes) + 1, 1, figsize=(9, 2.6 * (len(axes) + 1)), sharex=True)
    for row, axis in enumerate(axes):
        ax = grid[row]
        first = runs[0][1]
        if f"ref.ref.{axis}" not in first:
            sys.exit(f"{args.runs[0]}: no column ref.ref.{axis}")
        ax.plot(first["time"], first[f"ref.ref.{axis}"], "k--", lw=1.2, label="reference")
        for name, c in runs:
            ax.plot(c["time"], c[f"plant.q.{axis}"], lw=1.2, label=name)
        unit = "m" if axis in ("extension", "winch") else "rad"
        ax.set_ylabel(f"{axis} [{unit}]")
        ax.grid(alpha=0.3)
        ax.legend(loc="best", fontsize=8)
    ax = grid[-1]
    for name, c in runs:
        for axis in axes:
            if f"ctrl.cmd.{axis}" in c:
                ax.plot(c["time"], c[f"ctrl.cmd.{axis}"], lw=1.0, label=f"{name} cmd.{axis}")
    ax.set_ylabel("command [-1, 1]")
    ax.set_xlabel("time [s]")
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize=7, ncol=2)
    save(fig, args, "Reference vs measured and control effort")


def bode(args):
    with open(args.runs[0], newline="") as f:
        rows = list(csv.DictReader(f))
    fig, (gain, phase) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    for algorithm in dict.fromkeys(r["algorithm"] for r in rows):
        pts = sorted((float(r["frequency_hz"]), float(r["gain_db"]), float(r["phase_deg"]))
                     for r in rows if r["algorithm"] == algorithm)
        name = {"pid": "PID", "fopid_p": "FOPID-P"}.get(algorithm, algorithm)
        gain.semilogx([p[0] for p in pts], [p[1] for p in pts], "o-", label=name)
        phase.semilogx([p[0] for p in pts], [p[2] for p in pts], "o-", label=name)
    gain.set_ylabel("gain [dB]")
    phase.set_ylabel("phase [deg]")
    phase.set_xlabel("frequency [Hz]")
    for ax in (gain, phase):
        ax.grid(alpha=0.3, which="both")
        ax.legend()
    save(fig, args, "Closed-loop frequency response")


def convergence(args):
    fig, ax = plt.subplots(figsize=(8, 4))
    for path in args.runs:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
        n = [int(r["evaluation"]) for r in rows]
        name = os.path.basename(os.path.dirname(os.path.abspath(path))) if len(args.runs) == 1 else path
        name = args.labels.split(",")[args.runs.index(path)] if args.labels else name
        (line,) = ax.semilogy(n, [float(r["best"]) for r in rows], lw=1.5,
                              label=f"{name}: best so far")
        ax.semilogy(n, [float(r["objective"]) for r in rows], ".", ms=2, alpha=0.3,
                    color=line.get_color())
    ax.set_xlabel("evaluation")
    ax.set_ylabel("objective (training trials)")
    ax.grid(alpha=0.3, which="both")
    ax.legend()
    save(fig, args, "Tuning convergence")


def identification(args):
    run = read(args.runs[0])
    axes = [n.split(".", 1)[1] for n in run if n.startswith("logged.")]
    fig, grid = plt.subplots(2, len(axes), figsize=(7 * len(axes), 6), sharex=True, squeeze=False)
    t = run["time"]
    for i, axis in enumerate(axes):
        logged = run["logged." + axis]
        top, bottom = grid[0][i], grid[1][i]
        top.plot(t, logged, "k", lw=2, label="logged")
        for name, style in (("prior", "--"), ("identified", "-")):
            q = run[f"{name}.{axis}"]
            top.plot(t, q, style, lw=1, label=f"{name} twin")
            bottom.plot(t, [a - b for a, b in zip(q, logged)], style, lw=1, label=f"{name} twin")
        top.set_ylabel(f"{axis} position")
        bottom.set_ylabel(f"{axis}: replayed − logged")
        bottom.set_xlabel("time [s]")
        for ax in (top, bottom):
            ax.grid(alpha=0.3)
            ax.legend()
    save(fig, args, "Identification: logged vs replayed, " + label(args.runs[0]))


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("kind", choices=["response", "bode", "convergence", "identification"])
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--axes", default="luff")
    parser.add_argument("--out", required=True)
    parser.add_argument("--title", default="")
    parser.add_argument("--labels", default="", help="convergence: comma-separated curve names")
    args = parser.parse_args()
    for p in args.runs:
        if not os.path.exists(p):
            sys.exit(f"{p}: no such file")
    {"response": response, "bode": bode, "convergence": convergence,
     "identification": identification}[args.kind](args)


if __name__ == "__main__":
    main()
