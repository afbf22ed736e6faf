name: train-31
start: {x: 0.0, y: 0.0}
goal: {x: 7.394, y: 5.286}
obstacles:
  - {type: polygon, vertices: [[3.719, 4.764], [2.837, 5.307], [2.348, 4.649], [3.313, 3.972], [3.676, 4.507]]}
  - {type: polygon, vertices: [[4.729, 1.408], [4.092, 1.59], [4.663, 0.818]]}
  - {type: ellipse, center: [2.876, 3.012], radii: [1.062, 0.476], angle: 1.291}
  - {type: ellipse, center: [7.761, 8.348], radii: [0.934, 0.436], angle: 0.608}
  - {type: ellipse, center: [4.413, 3.68], radii: [0.544, 0.364], angle: 0.152}
  - {type: ellipse, center: [6.111, 1.261], radii: [0.349, 0.561], angle: -1.297}
