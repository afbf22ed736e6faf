name: s
start: {x: 0, y: 0}
goal: {x: 10, y: 10, z: 1}
obstacles:
  - {type: hexagon, center: [3, 4, 5]}
