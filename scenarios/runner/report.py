#!/usr/bin/python3
"""TerrLab run report: report.html with PNG plots, from a run folder's CSV files and metrics.json.

Usage: report.py RUN_DIR   (called by `terrlab report RUN_DIR` and after every run)
Needs Debian's python3-matplotlib (use /usr/bin/python3). Everything is local files: the page opens offline.
"""
import csv
import html
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

NEES2_LOW, NEES2_HIGH = 0.050635615968579795, 7.377758908227871  # chi-square(2) 2.5 % and 97.5 %
R_EARTH = 6371000.0


def read_csv(path):
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def col(rows, key):
    out = []
    for r in rows:
        v = r.get(key, "")
        out.append(float(v) if v not in ("", "nan") else math.nan)
    return out


def local_ne(rows, lat0, lon0):
    """North/east metres from (lat0, lon0) by a local tangent approximation (plots only)."""
    lat = col(rows, "lat_deg")
    lon = col(rows, "lon_deg")
    n = [math.radians(a - lat0) * R_EARTH for a in lat]
    e = [math.radians(b - lon0) * R_EARTH * math.cos(math.radians(lat0)) for b in lon]
    return n, e


def hillshade_image(run_dir, lat0, lon0):
    """(image, extent) of dtm_grid.csv (lat_deg, lon_deg, depth_m, row, col on a regular grid) if the run wrote it,
    placed in the same local north/east metres as the tracks."""
    rows = read_csv(os.path.join(run_dir, "dtm_grid.csv"))
    if not rows:
        return None
    import numpy as np
    from matplotlib.colors import LightSource

    r = np.array(col(rows, "row")).astype(int)
    c = np.array(col(rows, "col")).astype(int)
    d = np.array(col(rows, "depth_m"))
    grid = np.full((r.max() + 1, c.max() + 1), np.nan)
    grid[r, c] = d
    n, e = local_ne(rows, lat0, lon0)
    n, e = np.array(n), np.array(e)
    dn = (n.max() - n.min()) / max(1, grid.shape[0] - 1)
    de = (e.max() - e.min()) / max(1, grid.shape[1] - 1)
    z = -np.nan_to_num(grid, nan=np.nanmean(grid))
    shade = LightSource(azdeg=315, altdeg=45).hillshade(z, vert_exag=3, dx=de, dy=dn)
    return shade, (e.min(), e.max(), n.min(), n.max())


def campaign_page(out_dir):
    """campaign.html: the Monte Carlo summary of campaign.json with box plots of the per-run figures."""
    with open(os.path.join(out_dir, "campaign.json")) as f:
        c = json.load(f)
    navs = c.get("navigators", {})
    images = []
    if navs:
        names = sorted(navs)
        per_run = c.get("per_run", [])
        for key, title in (("rms_horizontal_error_m", "RMS horizontal error per run [m]"),
                           ("final_horizontal_error_m", "Final horizontal error per run [m]")):
            data = [[r[n][key] for r in per_run if n in r and r[n].get(key) is not None] for n in names]
            fig, ax = plt.subplots(figsize=(max(4, 1.5 * len(names)), 3.5))
            ax.boxplot(data, labels=names)
            ax.set_title(title)
            fig.tight_layout()
            fname = "campaign_" + key + ".png"
            fig.savefig(os.path.join(out_dir, fname), dpi=100)
            plt.close(fig)
            images.append((fname, title))

    def ms(d):
        if not d or d.get("mean") is None:
            return "&ndash;"
        return f"{d['mean']:.3g} &plusmn; {d['std']:.2g}"

    rows = []
    for name in sorted(navs):
        n = navs[name]
        rows.append(f"<tr><th>{html.escape(name)}</th><td>{n['runs']}</td><td>{ms(n.get('rms_horizontal_error_m'))}</td>"
                    f"<td>{ms(n.get('cep50_m'))}</td><td>{ms(n.get('cep95_m'))}</td><td>{ms(n.get('nees_mean'))}</td>"
                    f"<td>{ms(n.get('convergence_time_s'))}</td><td>{n.get('converged_runs', 0)}</td>"
                    f"<td>{n['diverged_runs']}</td></tr>")
    page = f"""<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>TerrLab Monte Carlo campaign</title>
<style>body{{font-family:sans-serif;margin:2em;max-width:1000px}} table{{border-collapse:collapse}}
td,th{{border:1px solid #ccc;padding:3px 8px;text-align:right}} img{{max-width:100%;border:1px solid #ddd}}</style>
</head><body><h1>Monte Carlo campaign</h1>
<p>{c['runs']} runs, {c['ok_runs']} completed; divergence: final error above {c['divergence_threshold_m']} m
or a diverged status. Mean &plusmn; standard deviation over runs.</p>
<table><tr><th></th><th>runs</th><th>RMS [m]</th><th>CEP50 [m]</th><th>CEP95 [m]</th><th>NEES</th>
<th>convergence [s]</th><th>converged</th><th>diverged</th></tr>{''.join(rows)}</table>
{''.join(f'<h2>{html.escape(t)}</h2><img src="{f}" alt="{html.escape(t)}">' for f, t in images)}
<p>Each run's own files are in run-&lt;seed&gt;/.</p></body></html>
"""
    with open(os.path.join(out_dir, "campaign.html"), "w") as f:
        f.write(page)


def main(run_dir):
    if os.path.exists(os.path.join(run_dir, "campaign.json")):
        campaign_page(run_dir)
        return
    metrics = {}
    mpath = os.path.join(run_dir, "metrics.json")
    if os.path.exists(mpath):
        with open(mpath) as f:
            metrics = json.load(f)
    truth = read_csv(os.path.join(run_dir, "truth.csv"))
    nav = read_csv(os.path.join(run_dir, "nav.csv"))
    fixes = {}
    for name in sorted(os.listdir(run_dir)):
        if name.startswith("fix_") and name.endswith(".csv"):
            fixes[name[4:-4]] = read_csv(os.path.join(run_dir, name))
    images = []

    if truth:
        lat0, lon0 = float(truth[0]["lat_deg"]), float(truth[0]["lon_deg"])
        fig, ax = plt.subplots(figsize=(8, 7))
        shade = hillshade_image(run_dir, lat0, lon0)
        if shade is not None:
            ax.imshow(shade[0], extent=shade[1], origin="lower", cmap="gray", alpha=0.8)
        n, e = local_ne(truth, lat0, lon0)
        ax.plot(e, n, "k-", lw=1.5, label="truth")
        if nav:
            n, e = local_ne(nav, lat0, lon0)
            ax.plot(e, n, "-", lw=1, color="tab:red", label="INS (nav)")
        for name, rows in fixes.items():
            n, e = local_ne(rows, lat0, lon0)
            ax.plot(e, n, ".", ms=3, label=name)
        ax.set_xlabel("east [m]")
        ax.set_ylabel("north [m]")
        ax.set_aspect("equal")
        ax.legend(loc="best", fontsize=8)
        ax.set_title("Tracks" + (" over the DTM hillshade" if shade is not None else ""))
        fig.tight_layout()
        fig.savefig(os.path.join(run_dir, "tracks.png"), dpi=110)
        plt.close(fig)
        images.append(("tracks.png", "Tracks: truth, INS and every estimator"))

    series = ([("INS", nav)] if nav else []) + list(fixes.items())
    if series:
        fig, axes = plt.subplots(len(series), 1, figsize=(9, 2.6 * len(series)), sharex=True, squeeze=False)
        for ax, (name, rows) in zip(axes[:, 0], series):
            t = col(rows, "t_s")
            err = col(rows, "horizontal_error_m")
            nn = col(rows, "cov_nn_m2")
            ee = col(rows, "cov_ee_m2")
            bound = [3 * math.sqrt(a + b) if not (math.isnan(a) or math.isnan(b)) else math.nan for a, b in zip(nn, ee)]
            ax.plot(t, err, "-", lw=1, label="horizontal error")
            ax.plot(t, bound, "--", lw=1, color="gray", label="3 sigma")
            ax.set_ylabel("[m]")
            ax.set_title(name, fontsize=9)
            ax.legend(loc="upper right", fontsize=7)
        axes[-1, 0].set_xlabel("time [s]")
        fig.tight_layout()
        fig.savefig(os.path.join(run_dir, "errors.png"), dpi=100)
        plt.close(fig)
        images.append(("errors.png", "Horizontal error with the 3-sigma bound of each estimate"))

        fig, ax = plt.subplots(figsize=(9, 3.5))
        for name, rows in series:
            ax.semilogy(col(rows, "t_s"), col(rows, "nees"), ".", ms=2, label=name)
        ax.axhspan(NEES2_LOW, NEES2_HIGH, color="green", alpha=0.12, label="95 % band (2 DOF)")
        ax.set_xlabel("time [s]")
        ax.set_ylabel("horizontal NEES")
        ax.legend(loc="best", fontsize=7)
        fig.tight_layout()
        fig.savefig(os.path.join(run_dir, "nees.png"), dpi=100)
        plt.close(fig)
        images.append(("nees.png", "Horizontal NEES with the chi-square 95 % band"))

    run = metrics.get("run", {})
    rows_html = []
    keys = ["fixes", "rms_horizontal_error_m", "cep50_m", "cep95_m", "final_horizontal_error_m", "nees_mean",
            "nees_within_95_pct", "convergence_time_s"]

    def fmt(v):
        if v is None:
            return "&ndash;"
        if isinstance(v, float):
            return f"{v:.3g}"
        return html.escape(str(v))

    table = [("INS", metrics["ins"])] if "ins" in metrics else []
    table += sorted(metrics.get("estimators", {}).items())
    for name, m in table:
        rows_html.append("<tr><th>" + html.escape(name) + "</th>" + "".join(f"<td>{fmt(m.get(k))}</td>" for k in keys) + "</tr>")
    page = f"""<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>TerrLab run {html.escape(str(run.get('scenario', '')))}</title>
<style>body{{font-family:sans-serif;margin:2em;max-width:1000px}} table{{border-collapse:collapse}}
td,th{{border:1px solid #ccc;padding:3px 8px;text-align:right}} img{{max-width:100%;border:1px solid #ddd}}</style>
</head><body>
<h1>TerrLab run: {html.escape(str(run.get('scenario', '?')))} (seed {fmt(run.get('seed'))})</h1>
<p>{'completed' if run.get('ok') else 'FAILED: ' + html.escape(str(run.get('failure', '')))};
{fmt(run.get('sim_duration_s'))} s simulated in {fmt(run.get('wall_s'))} s ({fmt(run.get('rtf'))}x real time),
{fmt(run.get('steps'))} steps, {fmt(run.get('rejected_samples'))} samples rejected.</p>
<h2>Estimators</h2>
<table><tr><th></th>{''.join(f'<th>{k}</th>' for k in keys)}</tr>
{''.join(rows_html) if rows_html else '<tr><td colspan="9">no navigation in this run</td></tr>'}</table>
{''.join(f'<h2>{html.escape(c)}</h2><img src="{f}" alt="{html.escape(c)}">' for f, c in images)}
<p>Files: scenario.yaml, record.mcap, metrics.json, truth.csv, nav.csv, fix_*.csv.</p>
</body></html>
"""
    with open(os.path.join(run_dir, "report.html"), "w") as f:
        f.write(page)


if __name__ == "__main__":
    if len(sys.argv) != 2 or not os.path.isdir(sys.argv[1]):
        sys.stderr.write("usage: report.py RUN_DIR\n")
        sys.exit(2)
    main(sys.argv[1])
