#!/usr/bin/env python3
"""The paper's size/accuracy trade-off as a figure: bore diameter and azimuth error against
the tilt beta, both computed by the `fluxgate` CLI (housing, and budget at a fixed
tolerance). Writes docs/housing-tradeoff.png and prints the table it plotted.

    cargo build --release -p fluxgate-cli && python3 scripts/housing-tradeoff.py

Needs matplotlib (pip install matplotlib); not part of ./test.sh.
"""
import csv
import io
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FLUXGATE = os.path.join(ROOT, "target", "release", "fluxgate")
PRESET = os.path.join(ROOT, "review", "presets", "mwd-grade.json")
LENGTH_MM, DIAMETER_MM = 25.0, 3.0
BETAS = list(range(0, 76, 5))


def run(args):
    out = subprocess.run([FLUXGATE, *args], check=True, capture_output=True, text=True)
    return list(csv.DictReader(io.StringIO(out.stdout)))


def main():
    housing = run(["housing", "--length", str(LENGTH_MM), "--diameter", str(DIAMETER_MM),
                   "--beta", f"0:{BETAS[-1]}:5"])
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for beta, h in zip(BETAS, housing):
            layout = os.path.join(tmp, "layout.json")
            with open(layout, "w") as f:
                json.dump({"beta1": beta, "beta2": beta}, f)
            summary = run(["budget", "--layout", layout, "--tolerance", PRESET,
                           "--method", "exact"])
            alpha = next(r for r in summary if r["quantity"] == "alpha")
            rows.append((beta, float(h["inner_diameter"]), float(h["noise_gain"]),
                         float(alpha["rms"]), float(alpha["p95_abs"])))
    print("beta,inner_diameter_mm,noise_gain,alpha_rms_deg,alpha_p95_abs_deg")
    for r in rows:
        print(",".join(f"{x:.4g}" for x in r))

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, bore_axis = plt.subplots(figsize=(8, 4.6), dpi=120)
    betas = [r[0] for r in rows]
    bore_axis.plot(betas, [r[1] for r in rows], color="#0072B2", marker="o",
                   label=f"bore diameter (core {LENGTH_MM:g} × {DIAMETER_MM:g} mm)")
    bore_axis.set_xlabel("tilt β1 = β2 (degrees)")
    bore_axis.set_ylabel("smallest bore diameter (mm)", color="#0072B2")
    bore_axis.tick_params(axis="y", colors="#0072B2")
    bore_axis.grid(alpha=0.3)
    error_axis = bore_axis.twinx()
    error_axis.plot(betas, [r[3] for r in rows], color="#D55E00", marker="s",
                    label="azimuth error, rms")
    error_axis.plot(betas, [r[4] for r in rows], color="#D55E00", marker="^",
                    linestyle="--", label="azimuth error, p95 |err|")
    error_axis.set_ylabel("azimuth error (degrees)", color="#D55E00")
    error_axis.tick_params(axis="y", colors="#D55E00")
    error_axis.set_ylim(bottom=0)
    lines = bore_axis.get_lines() + error_axis.get_lines()
    bore_axis.legend(lines, [l.get_label() for l in lines], loc="center left", fontsize=9)
    bore_axis.set_title("Tilting the fluxgates: a smaller housing, a larger azimuth error\n"
                        "(exact recovery, MWD-grade tolerance preset, 100 000 trials each)",
                        fontsize=10)
    fig.tight_layout()
    target = os.path.join(ROOT, "docs", "housing-tradeoff.png")
    fig.savefig(target)
    print(f"wrote {os.path.relpath(target, ROOT)}", file=sys.stderr)


if __name__ == "__main__":
    main()
