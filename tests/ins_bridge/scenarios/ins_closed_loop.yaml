# ins_bridge beside a test truth publisher (tests/ins_bridge/ins_truth_publisher.cc): VehicleTruth at
# 100 Hz, TRN-like PositionFix of estimator 'pmf' every 5 s (fused 90 ms in the past), one 1 km off at 30 s.
name: ins_closed_loop
seed: 42
duration_s: 60
step_s: 0.1
participants:
  - name: truth
    executable: ins_truth_publisher
    role: test
    args: [--fix-every-s, "5", --bad-fix-at-s, "30"]
  - name: ins
    executable: ins_bridge
    role: ins_bridge
    config:
      ins:
        model: strapdown
        aiding: [pmf]
        rate_hz: 10
        imu: {grade: tactical, rate_hz: 100}
        initial: {horizontal_std_m: 20}
