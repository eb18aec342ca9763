#!/usr/bin/python3
"""Writes the stand-in "post-processed" trajectory of scenarios/real_trajectory.yaml from a run's truth.csv.

We have no real AUV trajectory to ship, so this takes the true track of a vehicle_sim run over the Monterey
Canyon head and writes it the way a navigation post-processor and an attitude sensor would deliver it: two
files at different rates on a mission clock that is not the simulation clock (seconds of day, the attitude
clock offset by 30 ms from the position clock). Replace both files by your own (same columns) to evaluate
TRN along a real mission.

Usage: make_trajectory.py RUN_DIR/truth.csv OUT_DIR [--seconds 610]
Regenerate: ./terrlab run scenarios/monterey_dvl.yaml --out /tmp/m && \
            /usr/bin/python3 scenarios/data/real_trajectory/make_trajectory.py /tmp/m/truth.csv scenarios/data/real_trajectory
"""
import csv
import math
import os
import sys

MISSION_CLOCK_S = 43200.0   # sim time 0 is 12:00:00 on the mission clock
POSITION_RATE_HZ = 1.0
ATTITUDE_RATE_HZ = 5.0
ATTITUDE_CLOCK_OFFSET_S = 0.03


def main(truth_csv, out_dir, seconds):
    with open(truth_csv, newline="") as f:
        rows = [r for r in csv.DictReader(f) if float(r["t_s"]) <= seconds + 1e-9]
    by_t = {round(float(r["t_s"]) * 100): r for r in rows}   # truth at 100 Hz

    def at(t_s):
        return by_t.get(round(t_s * 100))

    def write(name, comment, columns, rate_hz, clock_offset_s, values):
        """One file of samples at rate_hz on the mission clock (+ clock_offset_s), where the truth has them."""
        with open(os.path.join(out_dir, name), "w") as f:
            f.write(f"# {comment}\n")
            f.write(f"time_s,{columns}\n")
            k = 0
            while k / rate_hz <= seconds:
                r = at(k / rate_hz)
                if r:
                    f.write(f"{MISSION_CLOCK_S + clock_offset_s + k / rate_hz:.3f},{values(r)}\n")
                k += 1

    os.makedirs(out_dir, exist_ok=True)
    write("position.csv", "post-processed position (stand-in: see make_trajectory.py); time on the mission clock",
          "lat_deg,lon_deg,depth_m", POSITION_RATE_HZ, 0.0,
          lambda r: f"{float(r['lat_deg']):.9f},{float(r['lon_deg']):.9f},{float(r['depth_m']):.3f}")
    write("attitude.csv", "attitude sensor (stand-in: see make_trajectory.py); time on the mission clock + 30 ms",
          "roll_deg,pitch_deg,heading_deg", ATTITUDE_RATE_HZ, ATTITUDE_CLOCK_OFFSET_S,
          lambda r: f"{math.degrees(float(r['roll_rad'])):.4f},{math.degrees(float(r['pitch_rad'])):.4f},"
                    f"{math.degrees(float(r['heading_rad'])) % 360.0:.4f}")


if __name__ == "__main__":
    args = sys.argv[1:]
    secs = 610.0
    if "--seconds" in args:
        i = args.index("--seconds")
        secs = float(args[i + 1])
        del args[i:i + 2]
    if len(args) != 2:
        sys.stderr.write(__doc__)
        sys.exit(2)
    main(args[0], args[1], secs)
