name: s
start: {x: 0, y: 0
goal: [10, 1e999]
