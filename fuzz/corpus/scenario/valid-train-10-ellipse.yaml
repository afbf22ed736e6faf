name: train-10
start: {x: 0.0, y: 0.0}
goal: {x: 8.317, y: 2.788}
obstacles:
  - {type: ellipse, center: [8.179, 4.761], radii: [0.636, 0.488], angle: 0.303}
