name: train-00
start: {x: 0.0, y: 0.0}
goal: {x: 3.553, y: 5.761}
obstacles: []
