# The viewer's browser test: a walk too long for 150 steps (every method times out there unless
# it collides), and a short one with a few obstacles.
- name: long-walk
  start: {x: 0, y: 0}
  goal: {x: 45, y: 4}
  obstacles:
    - {type: circle, center: [4.0, 1.6], radius: 0.6}
    - {type: ellipse, center: [9.0, -0.8], radii: [1.0, 0.5], angle: 0.4}
    - {type: polygon, vertices: [[14, 2.0], [16, 2.2], [15.4, 3.4]]}
- name: short-walk
  start: {x: 0, y: 0}
  goal: {x: 6, y: 5}
  obstacles:
    - {type: circle, center: [2.5, 2.0], radius: 0.7}
    - {type: circle, center: [4.5, 3.5], radius: 0.5}
