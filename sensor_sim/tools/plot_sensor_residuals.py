"""Plot sensor_residuals.json: per sensor, the mean residual per beam with its 5-95 % band.

Usage: /usr/bin/python3 plot_sensor_residuals.py sensor_residuals.json out.png
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(json_file, png_file):
    with open(json_file) as f:
        data = json.load(f)
    sensors = data.get("sensors", {})
    fig, axes = plt.subplots(max(1, len(sensors)), 1, figsize=(8, 2.6 * max(1, len(sensors))), squeeze=False)
    for ax, (name, s) in zip(axes[:, 0], sorted(sensors.items())):
        beams = [b for b in s["beams"] if b["mean_m"] is not None]
        x = [b["beam"] for b in beams]
        ax.fill_between(x, [b["p05_m"] for b in beams], [b["p95_m"] for b in beams], alpha=0.3, label="5-95 %")
        ax.plot(x, [b["mean_m"] for b in beams], "o-", ms=3, label="mean")
        ax.axhline(0.0, color="k", lw=0.5)
        a = s["all"]
        ax.set_title(f"{name}: {a['count']} beams, mean {a['mean_m'] or 0:.3f} m, std {a['std_m'] or 0:.3f} m")
        ax.set_xlabel("beam")
        ax.set_ylabel("residual (m)")
        ax.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    fig.savefig(png_file, dpi=100)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
