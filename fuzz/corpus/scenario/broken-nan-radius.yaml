name: s
start: {x: 0, y: 0}
goal: {x: 10, y: 10}
obstacles:
  - {type: circle, center: [3, 4], radius: .nan}
