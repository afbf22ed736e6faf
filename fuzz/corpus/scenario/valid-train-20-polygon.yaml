name: train-20
start: {x: 0.0, y: 0.0}
goal: {x: 2.894, y: 9.946}
obstacles:
  - {type: polygon, vertices: [[6.736, 2.954], [6.496, 3.007], [6.417, 2.869], [5.847, 2.796], [5.889, 1.601], [6.942, 1.817]]}
  - {type: ellipse, center: [7.23, 2.818], radii: [0.351, 0.337], angle: 0.47}
