name: spec-example
start: {x: 0.0, y: 0.0, heading: 0.785}
goal: {x: 10.0, y: 10.0}
obstacles:
  - {type: circle, center: [3.0, 4.0], radius: 0.6}
  - {type: ellipse, center: [6.0, 5.0], radii: [0.8, 0.4], angle: 0.3}
  - {type: polygon, vertices: [[1, 1], [2, 1], [1.5, 2]]}
