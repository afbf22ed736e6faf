# carrot MuJoCo walker settings (docs/mujoco.md); every key is optional.
model: ""  # MJCF file; empty: the embedded carrot biped
swing_height: 0.08  # m, in [0, 0.5]
landing_depth: 0.003  # m, in [0, 0.05]
touchdown_phase: 0.5  # fraction of the step, in [0, 1]
touchdown_distance: 0.05  # m, in [0, 1]
late_touchdown_phase: 0.9  # fraction of the step, in [0, 1]
fall_height: 0.6  # m, in [0, 2]
fall_tilt: 0.6  # rad, in [0, 3.2]
start_shift: 0.65  # fraction, in [0, 1]
settle_time: 1.5  # s, in [0, 60]
record_period: 0.01  # s, in [0.001, 10]
push_duration: 0.1  # s, in [0.001, 0.4]
com_height_kp: 400  # 1/s^2, >= 0
com_height_kd: 40  # 1/s, >= 0
balance_kp: 60  # 1/s^2, >= 0
balance_kd: 16  # 1/s, >= 0
torso_kp: 400  # 1/s^2, >= 0
torso_kd: 40  # 1/s, >= 0
swing_kp: 1600  # 1/s^2, >= 0
swing_kd: 80  # 1/s, >= 0
contact_kd: 20  # 1/s, >= 0
com_weight: 100  # weight, >= 0
torso_weight: 3  # weight, >= 0
swing_weight: 3  # weight, >= 0
acceleration_weight: 0.0001  # weight, >= 1e-12
force_weight: 1e-06  # weight, >= 1e-12
moment_weight: 0.01  # weight, >= 0
yaw_moment_weight: 0.001  # weight, >= 0
load_weight: 0.0001  # weight, >= 0
