swing_height: 0.1
torso_kp: 250
model: models/biped.xml
