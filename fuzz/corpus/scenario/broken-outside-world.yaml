name: s
start: {x: 0, y: 0}
goal: {x: 600, y: 10}
obstacles: {type: circle}
