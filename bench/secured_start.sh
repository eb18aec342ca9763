#!/usr/bin/env bash
# The reproduction of Fast DDS 2.9.1's secured-discovery faults (docs/SECURITY.md): ROUNDS rounds of PAR secured
# four-participant runs started at once (test participants, 5 s simulated), counting the attempts the runner needed
# and the participants killed in the security plugin. Opt-in, not part of ./terrlab test; needs the test binaries
# (`./terrlab test` or `cmake --build build/release`).
#   bench/secured_start.sh [ROUNDS] [PAR] [OUT_DIR]      (default 20 3 runs/secured_start)
# TERRLAB_FASTDDS_LOG=warning adds Fast DDS's own warnings to the participants' logs.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
rounds="${1:-20}"
par="${2:-3}"
out="${3:-$here/runs/secured_start}"
bin="${TERRLAB_BIN:-$here/build/release/bin}"
[ -x "$bin/test_participant" ] || { echo "secured_start: $bin/test_participant missing: build the tests first" >&2; exit 2; }
rm -rf "$out" && mkdir -p "$out"
"$bin/terrlab" certs "$out/certs" --participants terrlab,p1,p2,p3,p4 --grant p1=VehicleTruth --grant p2=NavSolution \
  --grant p3=BathyPing > /dev/null
cat > "$out/secured_four.yaml" <<YAML
name: secured_four
seed: 7
duration_s: 5
step_s: 0.1
output: {report: false}
participants:
  - {name: p1, executable: test_participant, args: [--publish, VehicleTruth, --samples-per-step, "10"]}
  - {name: p2, executable: test_participant, args: [--subscribe, VehicleTruth, --publish, NavSolution]}
  - {name: p3, executable: test_participant, args: [--subscribe, "VehicleTruth,NavSolution", --publish, BathyPing]}
  - {name: p4, executable: test_participant, args: [--subscribe, "VehicleTruth,NavSolution,BathyPing"]}
security:
  enabled: true
  dir: $out/certs
YAML
for r in $(seq 1 "$rounds"); do
  for j in $(seq 1 "$par"); do
    ( rc=0; "$bin/terrlab" run "$out/secured_four.yaml" --out "$out/r$r-$j" > "$out/r$r-$j.log" 2>&1 || rc=$?
      echo "$rc" > "$out/r$r-$j.rc" ) &
  done
  wait || true
done
runs=$((rounds * par))
failed=$(cat "$out"/r*.rc | grep -cv '^0$' || true)
stalls=$(grep -h "starting the participants again" "$out"/r*.log | grep -c "not ready after" || true)
crashes=$(grep -h "starting the participants again" "$out"/r*.log | grep -c "killed by signal" || true)
echo "secured_start: $runs runs ($rounds x $par at once): $stalls restarts after a stall, $crashes after a crash" \
     "in the security plugin; $failed runs failed"
