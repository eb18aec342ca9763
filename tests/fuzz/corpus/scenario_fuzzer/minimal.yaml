name: minimal
duration_s: 1
