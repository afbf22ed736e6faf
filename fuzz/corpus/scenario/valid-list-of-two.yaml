- name: a
  start: [0, 0]
  goal: [5, 5]
- name: b
  start: {x: 1, y: 1}
  goal: {x: -4, y: 2}
  obstacles: [{type: circle, center: [-2, 1.5], radius: 0.3}]
