com_weight: heavy
torso_kp: 1
torso_kp: 2
swing_heigth: 0.1
