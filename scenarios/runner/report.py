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


def read_named_csvs(run_dir, prefix):
    """{name: rows} of the files run_dir/<prefix><name>.csv, by name (one per estimator or sensor)."""
    return {f[len(prefix):-4]: read_csv(os.path.join(run_dir, f)) for f in sorted(os.listdir(run_dir))
            if f.startswith(prefix) and f.endswith(".csv")}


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


def interp(rows, t, key):
    """Linear interpolation of column key of rows (sorted by t_s) at time t; NaN outside."""
    ts = col(rows, "t_s")
    vs = col(rows, key)
    import bisect
    i = bisect.bisect_left(ts, t)
    if i < len(ts) and ts[i] == t:
        return vs[i]
    if i == 0 or i >= len(ts):
        return math.nan
    a = (t - ts[i - 1]) / (ts[i] - ts[i - 1])
    return vs[i - 1] + a * (vs[i] - vs[i - 1])


def snapshot_figure(run_dir, truth, nav, fixes):
    """The estimators' beliefs at a few times (PMF density cells, PF particles), centred on the true
    position, with the navigation (a priori) and the estimator's fix: like the TerrLab paper's Figures 3-4."""
    snaps = {name: rows for name, rows in read_named_csvs(run_dir, "snapshot_").items() if rows}
    if not snaps or not truth:
        return None
    times = {n: sorted({float(r["t_s"]) for r in rows}) for n, rows in snaps.items()}
    ncols = max(len(t) for t in times.values())
    fig, axes = plt.subplots(len(snaps), ncols, figsize=(3.2 * ncols, 3.1 * len(snaps)), squeeze=False)
    for row, (name, rows) in enumerate(snaps.items()):
        for c in range(ncols):
            ax = axes[row, c]
            if c >= len(times[name]):
                ax.axis("off")
                continue
            t = times[name][c]
            lat0, lon0 = interp(truth, t, "lat_deg"), interp(truth, t, "lon_deg")
            sel = [r for r in rows if float(r["t_s"]) == t]
            n, e = local_ne(sel, lat0, lon0)
            v = col(sel, "value")
            kind = sel[0]["kind"]
            if kind == "pdf":
                sc = ax.scatter(e, n, c=v, s=4, marker="s", cmap="viridis", linewidths=0)
            else:
                sc = ax.scatter(e, n, c=v, s=2, cmap="viridis", linewidths=0)
            ax.plot([0], [0], "k+", ms=12, mew=2, label="truth")
            if nav:
                nn, ne = local_ne([{"lat_deg": interp(nav, t, "lat_deg"), "lon_deg": interp(nav, t, "lon_deg")}], lat0, lon0)
                ax.plot(ne, nn, "rx", ms=9, mew=2, label="navigation")
            fx = fixes.get(name, [])
            if fx:
                fn, fe = local_ne([{"lat_deg": interp(fx, t, "lat_deg"), "lon_deg": interp(fx, t, "lon_deg")}], lat0, lon0)
                ax.plot(fe, fn, "o", mfc="none", color="cyan", ms=9, mew=2, label="estimate")
            ax.set_aspect("equal")
            ax.set_title(f"{name} ({'density' if kind == 'pdf' else 'particles'}) t = {t:.0f} s", fontsize=8)
            ax.tick_params(labelsize=7)
            if c == 0:
                ax.set_ylabel("north of truth [m]", fontsize=7)
            if row == len(snaps) - 1:
                ax.set_xlabel("east of truth [m]", fontsize=7)
            if row == 0 and c == 0:
                ax.legend(loc="lower left", fontsize=6)
    fig.tight_layout()
    fig.savefig(os.path.join(run_dir, "snapshots.png"), dpi=90)
    plt.close(fig)
    return ("snapshots.png", "Estimator beliefs at a few times (PMF density, particle cloud), centred on the truth: "
            "+ truth, x navigation, o estimate")


def residual_figure(run_dir):
    """Each beam's measured depth minus the DTM at its footprint, placed by the true pose and by the
    navigation, over time and as histograms, one row per sensor."""
    sensors = {name: rows for name, rows in read_named_csvs(run_dir, "residuals_").items() if rows}
    if not sensors:
        return None
    fig, axes = plt.subplots(len(sensors), 2, figsize=(10, 2.8 * len(sensors)), squeeze=False,
                             gridspec_kw={"width_ratios": [3, 1]})
    for row, (name, rows) in enumerate(sensors.items()):
        t = col(rows, "t_s")
        rt = col(rows, "residual_truth_m")
        rn = col(rows, "residual_nav_m")
        ax = axes[row, 0]
        ax.plot(t, rn, ".", ms=1, color="tab:red", alpha=0.5, label="footprint by navigation")
        ax.plot(t, rt, ".", ms=1, color="k", alpha=0.5, label="footprint by truth")
        ax.set_ylabel("measured - DTM [m]", fontsize=8)
        ax.set_title(name, fontsize=9)
        ax.legend(loc="upper right", fontsize=7, markerscale=6)
        good_t = [x for x in rt if not math.isnan(x)]
        good_n = [x for x in rn if not math.isnan(x)]
        ax2 = axes[row, 1]
        if good_t:
            lim = max(1.0, sorted(abs(x) for x in good_t)[int(0.99 * (len(good_t) - 1))] * 1.5)
            ax.set_ylim(-4 * lim, 4 * lim)
            bins = [(-lim + 2 * lim * k / 40) for k in range(41)]
            ax2.hist(good_t, bins=bins, color="k", alpha=0.6, label="truth")
            if good_n:
                ax2.hist(good_n, bins=bins, color="tab:red", alpha=0.4, label="navigation")
            mean = sum(good_t) / len(good_t)
            std = math.sqrt(sum((x - mean) ** 2 for x in good_t) / max(1, len(good_t) - 1))
            ax2.set_title(f"by truth: mean {mean:.2f} m, std {std:.2f} m", fontsize=8)
        ax2.tick_params(labelsize=7)
    axes[-1, 0].set_xlabel("time [s]")
    fig.tight_layout()
    fig.savefig(os.path.join(run_dir, "residuals.png"), dpi=90)
    plt.close(fig)
    return ("residuals.png", "Sensor residuals against the DTM: measured bottom depth minus the DTM at the footprint "
            "(by truth: sensor and DTM errors; by navigation: also the navigation error)")


def pcrb_over_runs(out_dir, name, times, bin_s):
    """The posterior Cramer-Rao bound of `name` as an RMS over the runs at the ensemble's epochs `times`:
    each run's last bound (run-*/pcrb_<name>.csv, column pcrb_sigma_m) before the epoch's bin ends, as the
    ensemble takes each run's last fix in the bin. None without bound files."""
    import bisect
    runs = []
    for d in sorted(os.listdir(out_dir)):
        path = os.path.join(out_dir, d, "pcrb_" + name + ".csv")
        if not os.path.exists(path):
            continue
        rows = read_csv(path)
        runs.append((col(rows, "t_s"), col(rows, "pcrb_sigma_m")))
    if not runs:
        return None
    out = []
    for t in times:
        end = t + (bin_s if bin_s > 0 else 1e-6)
        sq, n = 0.0, 0
        for ts, sig in runs:
            i = bisect.bisect_left(ts, end) - 1
            if i >= 0 and math.isfinite(sig[i]):
                sq += sig[i] ** 2
                n += 1
        if n == len(runs):
            out.append((t, math.sqrt(sq / n)))
    return out


def campaign_page(out_dir):
    """campaign.html: the Monte Carlo summary of campaign.json with box plots of the per-run figures."""
    with open(os.path.join(out_dir, "campaign.json")) as f:
        c = json.load(f)
    navs = c.get("navigators", {})
    images = []

    def keep(fig, fname, caption):
        """Saves fig as out_dir/fname, closed, and lists it on the page under caption."""
        fig.tight_layout()
        fig.savefig(os.path.join(out_dir, fname), dpi=100)
        plt.close(fig)
        images.append((fname, caption))

    if navs:
        names = sorted(navs)
        per_run = c.get("per_run", [])
        for key, title in (("rms_horizontal_error_m", "RMS horizontal error per run [m]"),
                           ("final_horizontal_error_m", "Final horizontal error per run [m]")):
            data = [[r[n][key] for r in per_run if n in r and r[n].get(key) is not None] for n in names]
            fig, ax = plt.subplots(figsize=(max(4, 1.5 * len(names)), 3.5))
            ax.boxplot(data, labels=names)
            ax.set_title(title)
            keep(fig, "campaign_" + key + ".png", title)

        # Ensemble NEES against its band, and the RMS over the runs against the bound, per navigator.
        for name in names:
            path = os.path.join(out_dir, "ensemble_" + name + ".csv")
            if not os.path.exists(path):
                continue
            rows = read_csv(path)
            if not rows:
                continue
            t = col(rows, "t_s")
            fig, ax = plt.subplots(figsize=(9, 3.5))
            ax.semilogy(t, col(rows, "nees_mean"), ".", ms=2, label=f"{name}: mean NEES over {navs[name].get('ensemble_runs')} runs")
            ax.fill_between(t, col(rows, "band_low"), col(rows, "band_high"), color="green", alpha=0.15,
                            label="95 % band of chi-square(2M)/M")
            ax.axvline(c.get("burn_in_s", 0), color="grey", lw=0.8, ls="--", label="burn-in")
            ax.set_xlabel("time [s]")
            ax.set_ylabel("ensemble NEES")
            ax.legend(loc="best", fontsize=7)
            keep(fig, "campaign_ensemble_nees_" + name + ".png", f"Ensemble NEES of {name} with its 95 % band")
            fig, ax = plt.subplots(figsize=(9, 3.5))
            ax.plot(t, col(rows, "rms_error_m"), lw=1, label=f"{name}: RMS error over the runs")
            bound = pcrb_over_runs(out_dir, name, t, navs[name].get("ensemble_bin_s") or 0)
            if bound:
                ax.plot([b[0] for b in bound], [b[1] for b in bound], "k--", lw=1, label="PCRB (RMS over the runs)")
            ax.set_xlabel("time [s]")
            ax.set_ylabel("horizontal [m]")
            ax.legend(loc="best", fontsize=7)
            keep(fig, "campaign_rms_" + name + ".png",
                 f"RMS error of {name} over the runs against the posterior Cramer-Rao bound")

    def ms(d):
        if not d or d.get("mean") is None:
            return "&ndash;"
        return f"{d['mean']:.3g} &plusmn; {d['std']:.2g}"

    def pct(v):
        return "&ndash;" if v is None else f"{v:.3g}"

    rows = []
    for name in sorted(navs):
        n = navs[name]
        rows.append(f"<tr><th>{html.escape(name)}</th><td>{n['runs']}</td><td>{ms(n.get('rms_after_burn_in_m'))}</td>"
                    f"<td>{ms(n.get('pcrb_rms_m'))}</td><td>{ms(n.get('efficiency'))}</td>"
                    f"<td>{ms(n.get('nees_over_999_pct'))}</td>"
                    f"<td>{pct(n.get('ensemble_nees_within_95_pct'))}</td><td>{pct(n.get('ensemble_nees_above_pct'))}</td>"
                    f"<td>{pct(n.get('ensemble_nees_below_pct'))}</td>"
                    f"<td>{ms(n.get('convergence_time_s'))}</td><td>{n.get('converged_runs', 0)}</td>"
                    f"<td>{n['diverged_runs']}</td></tr>")
    page = f"""<!DOCTYPE html>
<html><head><meta charset="utf-8"><title>TerrLab Monte Carlo campaign</title>
<style>body{{font-family:sans-serif;margin:2em;max-width:1000px}} table{{border-collapse:collapse}}
td,th{{border:1px solid #ccc;padding:3px 8px;text-align:right}} img{{max-width:100%;border:1px solid #ddd}}</style>
</head><body><h1>Monte Carlo campaign</h1>
<p>{c['runs']} runs, {c['ok_runs']} completed; divergence: final error above {c['divergence_threshold_m']} m
or a diverged status. Mean &plusmn; standard deviation over runs; RMS, PCRB and per-run NEES after the
{c.get('burn_in_s')} s burn-in. Ensemble NEES: share of the epochs common to every run whose mean NEES over the
runs is inside / above (overconfident) / below (conservative) the 95 % band of chi-square(2M)/M.</p>
<table><tr><th></th><th>runs</th><th>RMS after burn-in [m]</th><th>PCRB [m]</th><th>efficiency</th>
<th>NEES over 13.8 [%]</th><th>ensemble NEES in band [%]</th><th>above [%]</th><th>below [%]</th>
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
    fixes = read_named_csvs(run_dir, "fix_")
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
            pcrb = read_csv(os.path.join(run_dir, f"pcrb_{name}.csv")) if name != "INS" else []
            if pcrb:  # the posterior Cramer-Rao bound along the true track (1 sigma, sqrt of its trace)
                ax.plot(col(pcrb, "t_s"), col(pcrb, "pcrb_sigma_m"), "-", lw=1, color="tab:green", label="PCRB 1 sigma")
            ax.set_ylabel("[m]")
            ax.set_title(name, fontsize=9)
            ax.legend(loc="upper right", fontsize=7)
        axes[-1, 0].set_xlabel("time [s]")
        fig.tight_layout()
        fig.savefig(os.path.join(run_dir, "errors.png"), dpi=100)
        plt.close(fig)
        images.append(("errors.png", "Horizontal error with the 3-sigma bound of each estimate and the PCRB's 1 sigma"))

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

    snap_image = snapshot_figure(run_dir, truth, nav, fixes)
    if snap_image:
        images.append(snap_image)
    resid_image = residual_figure(run_dir)
    if resid_image:
        images.append(resid_image)

    run = metrics.get("run", {})
    rows_html = []
    # The referee's table (issue 13): accuracy after the burn-in against the Cramer-Rao bound, and
    # per-epoch consistency (an honest estimator has 0.1 % of its epochs over chi-square(2) at 0.999).
    keys = ["fixes", "rms_after_burn_in_m", "pcrb_rms_m", "efficiency", "nees_mean", "nees_over_999_pct",
            "nees_above_band_pct", "nees_below_band_pct", "convergence_time_s", "divergence_events",
            "rms_horizontal_error_m", "cep95_m"]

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
{''.join(rows_html) if rows_html else '<tr><td colspan="11">no navigation in this run</td></tr>'}</table>
{''.join(f'<h2>{html.escape(c)}</h2><img src="{f}" alt="{html.escape(c)}">' for f, c in images)}
<p>Files: scenario.yaml, record.mcap, metrics.json, truth.csv, nav.csv, fix_*.csv, pcrb_*.csv, snapshot_*.csv, residuals_*.csv, dtm_grid.csv.</p>
</body></html>
"""
    with open(os.path.join(run_dir, "report.html"), "w") as f:
        f.write(page)


if __name__ == "__main__":
    if len(sys.argv) != 2 or not os.path.isdir(sys.argv[1]):
        sys.stderr.write("usage: report.py RUN_DIR\n")
        sys.exit(2)
    main(sys.argv[1])
