late_touchdown_phase: 2
swing_kp: -1
