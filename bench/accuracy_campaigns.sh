#!/usr/bin/env bash
# The accuracy tables of docs/PERFORMANCE.md: every shipped scenario over SEEDS seeds (default 10) through
# `terrlab montecarlo`, judged by the referee (ensemble NEES over the seeds, RMS after the burn-in, PCRB).
# Opt-in (40-55 min on 2 cores, measured): not part of ./terrlab test.
#   bench/accuracy_campaigns.sh [OUT_DIR] [SEEDS]
# Prints one table row per navigator and campaign; the campaigns stay in OUT_DIR (default runs/accuracy).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
out="${1:-$here/runs/accuracy}"
seeds="${2:-10}"
terrlab="${TERRLAB_BIN:-$here/build/release/bin}/terrlab"  # TERRLAB_BIN: a copy, to keep building meanwhile
if [ -n "${TERRLAB_BIN:-}" ]; then
  :
elif [ -x "$terrlab" ]; then  # only what a run needs (not the tests)
  cmake --build "$here/build/release" --target terrlab vehicle_sim sensor_sim ins_bridge terrain_nav > /dev/null
else
  "$here/terrlab" build
fi
mkdir -p "$out"

campaign() {  # NAME SCENARIO [--set ...]
  local name="$1" scenario="$2"
  shift 2
  if [ ! -f "$out/$name/campaign.json" ]; then
    "$terrlab" montecarlo "$here/scenarios/$scenario" --runs "$seeds" --jobs 1 --out "$out/$name" "$@" \
      > "$out/$name.log" 2>&1 || { echo "campaign $name failed: see $out/$name.log" >&2; return 1; }
  fi
}

campaign default default.yaml
campaign flat_plain flat_plain.yaml --set duration_s=300 --set evaluation.burn_in_s=100
campaign self_similar self_similar.yaml --set duration_s=300 --set evaluation.burn_in_s=100
campaign default_open default.yaml --set 'ins.aiding=[]'
campaign monterey_dvl monterey_dvl.yaml
campaign basic_straight_line basic_straight_line.yaml
campaign real_trajectory real_trajectory.yaml

/usr/bin/python3 - "$out" <<'PY'
import json, os, sys
out = sys.argv[1]
def f(d, key, digits=3):
    v = d.get(key)
    if isinstance(v, dict):
        if v.get("mean") is None:
            return "-"
        return f"{v['mean']:.{digits}g} ± {v['std']:.2g}"
    return "-" if v is None else f"{v:.{digits}g}"
print("| campaign | navigator | RMS after burn-in [m] | PCRB [m] | efficiency | NEES over 13.8 [%] | "
      "ensemble NEES in band / above / below [%] | converged runs | convergence [s] |")
print("|---|---|---|---|---|---|---|---|---|")
for name in sorted(os.listdir(out)):
    path = os.path.join(out, name, "campaign.json")
    if not os.path.exists(path):
        continue
    c = json.load(open(path))
    for nav, n in c["navigators"].items():
        ens = n.get("ensemble_after_burn_in", {})
        band = "/".join(f(ens, k, 2) for k in ("ensemble_nees_within_95_pct", "ensemble_nees_above_pct", "ensemble_nees_below_pct"))
        print(f"| {name} ({c['runs']} seeds) | {nav} | {f(n, 'rms_after_burn_in_m')} | {f(n, 'pcrb_rms_m')} | "
              f"{f(n, 'efficiency')} | {f(n, 'nees_over_999_pct')} | {band} | {n.get('converged_runs')} | "
              f"{f(n, 'convergence_time_s')} |")
PY
