# The 140 training scenarios of this run: the train suite (50) and the stress suite's six
# families drawn with seeds 101, 102 and 103 (90; names s<seed>-stress-<family>-<i>).
- name: s101-stress-behind-0
  start: {x: 0.0, y: 0.0, heading: -2.644}
  goal: {x: 1.53, y: 8.1}
  obstacles:
  - type: polygon
    vertices:
    - [4.426, 7.908]
    - [3.937, 8.377]
    - [3.469, 8.17]
    - [4.24, 7.618]
    - [4.369, 7.74]
    - [4.479, 7.75]
  - type: ellipse
    center: [2.934, 5.906]
    radii: [1.159, 0.454]
    angle: -1.035
  - type: circle
    center: [7.085, 5.279]
    radius: 0.691
  - type: ellipse
    center: [5.947, 6.245]
    radii: [0.791, 0.708]
    angle: -1.283
  - type: polygon
    vertices:
    - [2.618, 7.53]
    - [1.445, 6.968]
    - [1.705, 6.554]
    - [1.889, 6.787]
    - [2.66, 7.102]
  - type: ellipse
    center: [3.212, 6.029]
    radii: [0.533, 0.413]
    angle: 1.406
- name: s101-stress-behind-1
  start: {x: 0.0, y: 0.0, heading: -2.326}
  goal: {x: 1.588, y: 9.179}
  obstacles:
  - type: circle
    center: [3.179, 4.98]
    radius: 0.638
  - type: polygon
    vertices:
    - [5.97, 6.498]
    - [4.814, 5.904]
    - [5.372, 4.73]
  - type: polygon
    vertices:
    - [3.285, 3.456]
    - [3.054, 3.501]
    - [2.696, 3.489]
    - [2.597, 3.344]
    - [2.681, 2.773]
  - type: circle
    center: [3.081, 7.309]
    radius: 0.879
  - type: ellipse
    center: [2.785, 1.418]
    radii: [0.844, 0.248]
    angle: 0.923
  - type: polygon
    vertices:
    - [2.788, 5.121]
    - [1.797, 4.654]
    - [1.893, 4.635]
    - [1.884, 4.35]
    - [2.788, 4.576]
- name: s101-stress-behind-2
  start: {x: 0.0, y: 0.0, heading: -2.809}
  goal: {x: 0.511, y: 9.579}
  obstacles:
  - type: polygon
    vertices:
    - [3.676, 1.832]
    - [3.018, 1.105]
    - [3.651, 1.091]
    - [3.707, 1.176]
  - type: polygon
    vertices:
    - [4.898, 8.512]
    - [4.02, 8.286]
    - [3.878, 7.761]
    - [4.642, 7.402]
    - [5.121, 7.949]
  - type: ellipse
    center: [2.858, 4.204]
    radii: [0.679, 0.355]
    angle: -1.189
  - type: polygon
    vertices:
    - [5.67, 3.715]
    - [5.641, 3.448]
    - [5.938, 2.851]
    - [6.465, 2.42]
    - [6.52, 2.573]
    - [7.191, 2.522]
    - [7.191, 2.93]
  - type: polygon
    vertices:
    - [3.016, 1.268]
    - [2.6, 1.542]
    - [1.258, 1.645]
    - [1.327, 1.01]
    - [1.474, 0.458]
    - [1.329, 0.173]
    - [2.813, 0.654]
  - type: circle
    center: [1.013, 3.14]
    radius: 0.84
- name: s101-stress-behind-3
  start: {x: 0.0, y: 0.0, heading: 2.454}
  goal: {x: 8.601, y: 0.678}
  obstacles:
  - type: circle
    center: [8.095, 7.677]
    radius: 0.447
  - type: circle
    center: [2.674, 5.389]
    radius: 0.676
  - type: circle
    center: [6.885, 6.799]
    radius: 0.466
  - type: ellipse
    center: [3.026, 7.662]
    radii: [0.503, 0.361]
    angle: -0.91
  - type: polygon
    vertices:
    - [1.617, 7.047]
    - [0.699, 7.075]
    - [0.773, 5.387]
    - [0.99, 5.137]
  - type: ellipse
    center: [2.968, 8.941]
    radii: [0.931, 0.518]
    angle: 0.14
- name: s101-stress-behind-4
  start: {x: 0.0, y: 0.0, heading: -2.66}
  goal: {x: 8.454, y: 0.59}
  obstacles:
  - type: ellipse
    center: [4.82, 8.524]
    radii: [0.329, 0.316]
    angle: -1.558
  - type: ellipse
    center: [6.788, 7.189]
    radii: [0.407, 0.499]
    angle: 0.904
  - type: circle
    center: [6.435, 2.613]
    radius: 0.59
  - type: ellipse
    center: [5.574, 7.392]
    radii: [0.528, 0.453]
    angle: -1.091
  - type: ellipse
    center: [2.877, 3.224]
    radii: [0.7, 0.263]
    angle: -0.987
  - type: polygon
    vertices:
    - [7.201, 7.009]
    - [6.982, 7.229]
    - [6.521, 7.212]
    - [6.383, 7.277]
    - [6.938, 6.421]
    - [7.071, 6.755]
- name: s101-stress-corridor-0
  start: {x: 0.0, y: 0.0}
  goal: {x: 1.508, y: 9.647}
  obstacles:
  - type: polygon
    vertices:
    - [1.298, 2.551]
    - [2.07, 7.491]
    - [1.774, 7.537]
    - [1.002, 2.597]
  - type: polygon
    vertices:
    - [-0.404, 2.817]
    - [0.369, 7.757]
    - [0.072, 7.803]
    - [-0.7, 2.863]
  - type: polygon
    vertices:
    - [4.671, 4.706]
    - [1.707, 5.169]
    - [1.661, 4.873]
    - [4.625, 4.41]
  - type: polygon
    vertices:
    - [-0.291, 5.482]
    - [-3.255, 5.945]
    - [-3.301, 5.649]
    - [-0.337, 5.185]
- name: s101-stress-corridor-1
  start: {x: 0.0, y: 0.0}
  goal: {x: 2.564, y: 10.184}
  obstacles:
  - type: polygon
    vertices:
    - [2.203, 2.654]
    - [3.423, 7.503]
    - [3.132, 7.576]
    - [1.912, 2.727]
  - type: polygon
    vertices:
    - [0.638, 3.048]
    - [1.859, 7.897]
    - [1.568, 7.97]
    - [0.348, 3.121]
  - type: polygon
    vertices:
    - [5.759, 4.492]
    - [2.85, 5.224]
    - [2.776, 4.933]
    - [5.686, 4.201]
  - type: polygon
    vertices:
    - [0.995, 5.691]
    - [-1.915, 6.424]
    - [-1.988, 6.133]
    - [0.921, 5.4]
- name: s101-stress-corridor-2
  start: {x: 0.0, y: 0.0}
  goal: {x: 0.758, y: 10.971}
  obstacles:
  - type: polygon
    vertices:
    - [0.908, 2.335]
    - [1.253, 7.323]
    - [0.953, 7.344]
    - [0.609, 2.355]
  - type: polygon
    vertices:
    - [-0.847, 2.456]
    - [-0.503, 7.444]
    - [-0.802, 7.465]
    - [-1.147, 2.477]
  - type: polygon
    vertices:
    - [4.084, 4.772]
    - [1.091, 4.979]
    - [1.07, 4.679]
    - [4.063, 4.472]
  - type: polygon
    vertices:
    - [-0.964, 5.12]
    - [-3.957, 5.327]
    - [-3.978, 5.028]
    - [-0.985, 4.821]
- name: s101-stress-corridor-3
  start: {x: 0.0, y: 0.0}
  goal: {x: 8.376, y: 0.154}
  obstacles:
  - type: polygon
    vertices:
    - [1.475, -1.533]
    - [6.475, -1.441]
    - [6.469, -1.141]
    - [1.47, -1.233]
  - type: polygon
    vertices:
    - [1.438, 0.515]
    - [6.437, 0.607]
    - [6.431, 0.907]
    - [1.432, 0.815]
  - type: polygon
    vertices:
    - [4.18, -4.483]
    - [4.125, -1.484]
    - [3.825, -1.489]
    - [3.88, -4.489]
  - type: polygon
    vertices:
    - [4.082, 0.864]
    - [4.027, 3.864]
    - [3.727, 3.858]
    - [3.782, 0.859]
- name: s101-stress-corridor-4
  start: {x: 0.0, y: 0.0}
  goal: {x: 8.354, y: 0.098}
  obstacles:
  - type: polygon
    vertices:
    - [0.865, -0.741]
    - [5.864, -0.683]
    - [5.861, -0.383]
    - [0.861, -0.441]
  - type: polygon
    vertices:
    - [0.842, 1.199]
    - [5.842, 1.258]
    - [5.838, 1.557]
    - [0.838, 1.499]
  - type: polygon
    vertices:
    - [3.55, -3.71]
    - [3.514, -0.71]
    - [3.214, -0.714]
    - [3.25, -3.714]
  - type: polygon
    vertices:
    - [3.488, 1.53]
    - [3.453, 4.53]
    - [3.153, 4.526]
    - [3.188, 1.526]
- name: s101-stress-dense-0
  start: {x: 0.0, y: 0.0}
  goal: {x: 1.455, y: 9.828}
  obstacles:
  - type: ellipse
    center: [2.311, 1.666]
    radii: [0.997, 0.37]
    angle: -1.194
  - type: ellipse
    center: [2.197, 6.227]
    radii: [0.685, 0.711]
    angle: -0.78
  - type: polygon
    vertices:
    - [2.963, 8.427]
    - [1.149, 8.067]
    - [1.416, 7.817]
    - [2.545, 7.41]
    - [2.661, 7.609]
    - [2.625, 8.012]
  - type: circle
    center: [4.275, 3.248]
    radius: 0.312
  - type: circle
    center: [8.473, 3.161]
    radius: 0.398
  - type: ellipse
    center: [5.223, 3.701]
    radii: [0.746, 0.747]
    angle: -1.034
  - type: polygon
    vertices:
    - [8.91, 5.536]
    - [8.658, 5.737]
    - [8.615, 5.801]
    - [8.524, 5.853]
    - [8.314, 5.013]
  - type: polygon
    vertices:
    - [4.026, 7.455]
    - [4.014, 7.644]
    - [3.789, 7.849]
    - [3.315, 7.357]
    - [3.968, 7.032]
    - [4.047, 7.142]
  - type: polygon
    vertices:
    - [3.86, 3.135]
    - [3.654, 3.25]
    - [2.985, 3.23]
    - [3.091, 2.831]
    - [3.312, 2.736]
    - [3.529, 2.734]
    - [3.588, 2.666]
  - type: polygon
    vertices:
    - [6.173, 4.36]
    - [5.161, 4.777]
    - [4.632, 4.505]
    - [4.547, 4.445]
    - [4.526, 3.77]
    - [5.059, 3.024]
- name: s101-stress-dense-1
  start: {x: 0.0, y: 0.0}
  goal: {x: 9.791, y: 4.266}
  obstacles:
  - type: circle
    center: [2.435, 1.521]
    radius: 0.894
  - type: polygon
    vertices:
    - [5.102, 3.183]
    - [4.316, 3.456]
    - [3.953, 2.874]
    - [3.542, 2.563]
    - [5.534, 2.602]
  - type: ellipse
    center: [2.319, 3.007]
    radii: [0.825, 0.78]
    angle: -1.005
  - type: polygon
    vertices:
    - [5.158, 4.231]
    - [4.148, 3.669]
    - [4.538, 3.137]
  - type: ellipse
    center: [7.805, 4.097]
    radii: [0.845, 0.576]
    angle: -0.708
  - type: ellipse
    center: [3.33, 3.809]
    radii: [0.391, 0.312]
    angle: -0.011
  - type: circle
    center: [3.197, 3.964]
    radius: 0.934
  - type: polygon
    vertices:
    - [9.223, 3.165]
    - [8.718, 3.474]
    - [8.894, 2.867]
    - [9.076, 2.925]
  - type: polygon
    vertices:
    - [2.934, 2.521]
    - [2.717, 2.632]
    - [2.299, 1.948]
    - [2.439, 0.783]
    - [3.652, 1.121]
  - type: circle
    center: [3.028, 2.768]
    radius: 0.555
  - type: circle
    center: [7.955, 2.519]
    radius: 0.635
  - type: ellipse
    center: [4.566, 1.183]
    radii: [0.753, 0.66]
    angle: -0.187
  - type: ellipse
    center: [8.16, 1.509]
    radii: [0.331, 0.325]
    angle: 0.383
  - type: circle
    center: [4.05, 3.682]
    radius: 0.843
- name: s101-stress-dense-2
  start: {x: 0.0, y: 0.0}
  goal: {x: 9.397, y: 3.482}
  obstacles:
  - type: polygon
    vertices:
    - [8.71, 2.188]
    - [7.241, 2.306]
    - [7.483, 1.671]
    - [7.938, 1.278]
    - [7.979, 1.195]
  - type: circle
    center: [4.14, 4.148]
    radius: 0.323
  - type: ellipse
    center: [8.547, 7.359]
    radii: [0.58, 0.697]
    angle: -1.245
  - type: ellipse
    center: [3.069, 8.336]
    radii: [0.509, 0.32]
    angle: 0.025
  - type: circle
    center: [1.378, 2.138]
    radius: 0.49
  - type: circle
    center: [7.45, 4.323]
    radius: 0.859
  - type: polygon
    vertices:
    - [2.437, 5.727]
    - [0.739, 5.476]
    - [2.511, 4.388]
  - type: circle
    center: [6.106, 2.516]
    radius: 0.938
  - type: polygon
    vertices:
    - [7.056, 5.563]
    - [7.03, 6.092]
    - [6.568, 6.018]
    - [6.19, 6.081]
    - [5.986, 5.053]
    - [6.776, 4.8]
    - [6.915, 5.043]
  - type: ellipse
    center: [8.729, 7.198]
    radii: [0.9, 0.369]
    angle: 0.706
- name: s101-stress-dense-3
  start: {x: 0.0, y: 0.0}
  goal: {x: 2.051, y: 9.483}
  obstacles:
  - type: polygon
    vertices:
    - [8.56, 7.469]
    - [8.434, 7.471]
    - [7.868, 7.664]
    - [7.392, 7.129]
    - [7.88, 6.718]
    - [7.844, 6.491]
  - type: circle
    center: [7.098, 1.61]
    radius: 0.953
  - type: circle
    center: [4.416, 6.745]
    radius: 0.484
  - type: ellipse
    center: [1.565, 4.385]
    radii: [0.365, 0.293]
    angle: -0.008
  - type: ellipse
    center: [4.251, 2.549]
    radii: [0.582, 0.607]
    angle: 1.037
  - type: ellipse
    center: [8.93, 3.969]
    radii: [0.498, 0.262]
    angle: -0.182
  - type: polygon
    vertices:
    - [8.107, 8.25]
    - [7.782, 7.508]
    - [8.978, 7.488]
  - type: circle
    center: [3.111, 8.296]
    radius: 0.49
  - type: ellipse
    center: [2.836, 2.213]
    radii: [0.754, 0.715]
    angle: -0.307
  - type: ellipse
    center: [6.153, 7.764]
    radii: [0.903, 0.339]
    angle: -0.037
  - type: ellipse
    center: [8.472, 6.09]
    radii: [0.708, 0.599]
    angle: -1.443
  - type: circle
    center: [3.495, 1.871]
    radius: 0.81
  - type: ellipse
    center: [1.031, 4.539]
    radii: [0.312, 0.666]
    angle: -1.325
- name: s101-stress-dense-4
  start: {x: 0.0, y: 0.0}
  goal: {x: 2.27, y: 8.548}
  obstacles:
  - type: ellipse
    center: [8.761, 1.674]
    radii: [0.484, 0.258]
    angle: 0.112
  - type: polygon
    vertices:
    - [2.754, 7.869]
    - [2.44, 7.612]
    - [2.416, 7.549]
    - [2.26, 7.486]
    - [2.384, 7.325]
    - [2.801, 6.913]
    - [3.221, 7.081]
  - type: ellipse
    center: [3.428, 4.776]
    radii: [0.832, 0.729]
    angle: -0.275
  - type: ellipse
    center: [6.809, 6.923]
    radii: [0.458, 0.586]
    angle: 0.951
  - type: circle
    center: [3.663, 5.478]
    radius: 0.415
  - type: circle
    center: [4.053, 3.04]
    radius: 0.54
  - type: ellipse
    center: [5.858, 1.167]
    radii: [0.956, 0.471]
    angle: -1.155
  - type: ellipse
    center: [5.378, 1.264]
    radii: [0.904, 0.328]
    angle: -1.036
  - type: polygon
    vertices:
    - [8.199, 2.172]
    - [8.038, 1.338]
    - [8.463, 1.151]
    - [8.535, 1.37]
    - [8.789, 1.41]
    - [8.806, 1.627]
  - type: ellipse
    center: [3.866, 5.639]
    radii: [0.779, 0.239]
    angle: -1.07
  - type: polygon
    vertices:
    - [7.35, 7.666]
    - [7.924, 7.093]
    - [8.127, 7.235]
    - [8.573, 7.731]
  - type: polygon
    vertices:
    - [7.613, 2.899]
    - [6.753, 2.735]
    - [6.643, 2.734]
    - [6.806, 1.581]
    - [7.432, 1.885]
  - type: circle
    center: [5.711, 8.299]
    radius: 0.975
  - type: circle
    center: [8.226, 1.6]
    radius: 0.647
- name: s101-stress-gap-0
  start: {x: 0.0, y: 0.0}
  goal: {x: 5.519, y: 6.863}
  obstacles:
  - type: polygon
    vertices:
    - [2.697, 3.296]
    - [-0.059, 5.512]
    - [-0.247, 5.278]
    - [2.509, 3.062]
  - type: polygon
    vertices:
    - [5.396, 1.125]
    - [3.665, 2.517]
    - [3.477, 2.284]
    - [5.208, 0.891]
  - type: circle
    center: [8.358, 4.909]
    radius: 0.612
  - type: circle
    center: [4.452, 2.829]
    radius: 0.557
- name: s101-stress-gap-1
  start: {x: 0.0, y: 0.0}
  goal: {x: 9.604, y: 0.867}
  obstacles:
  - type: polygon
    vertices:
    - [4.6, 0.581]
    - [4.3, 3.902]
    - [4.002, 3.875]
    - [4.302, 0.554]
  - type: polygon
    vertices:
    - [4.93, -3.069]
    - [4.735, -0.908]
    - [4.436, -0.935]
    - [4.631, -3.096]
  - type: circle
    center: [2.047, 1.274]
    radius: 0.818
  - type: polygon
    vertices:
    - [3.193, 7.3]
    - [2.545, 7.283]
    - [2.148, 6.812]
    - [2.419, 6.688]
    - [2.845, 6.37]
    - [3.045, 6.301]
- name: s101-stress-gap-2
  start: {x: 0.0, y: 0.0}
  goal: {x: 9.904, y: 4.625}
  obstacles:
  - type: polygon
    vertices:
    - [4.138, 4.402]
    - [3.604, 5.546]
    - [3.332, 5.419]
    - [3.866, 4.275]
  - type: polygon
    vertices:
    - [6.566, -0.797]
    - [4.801, 2.983]
    - [4.529, 2.856]
    - [6.294, -0.924]
- name: s101-stress-gap-3
  start: {x: 0.0, y: 0.0}
  goal: {x: 10.468, y: 1.721}
  obstacles:
  - type: polygon
    vertices:
    - [5.015, 2.729]
    - [4.752, 4.328]
    - [4.456, 4.28]
    - [4.719, 2.68]
  - type: polygon
    vertices:
    - [5.887, -2.579]
    - [5.214, 1.519]
    - [4.918, 1.47]
    - [5.591, -2.628]
  - type: polygon
    vertices:
    - [2.152, 8.704]
    - [1.759, 8.827]
    - [1.236, 8.589]
    - [1.483, 7.916]
    - [2.253, 7.474]
- name: s101-stress-gap-4
  start: {x: 0.0, y: 0.0}
  goal: {x: 6.65, y: 4.867}
  obstacles:
  - type: polygon
    vertices:
    - [2.961, 2.339]
    - [0.976, 5.051]
    - [0.733, 4.874]
    - [2.719, 2.162]
  - type: polygon
    vertices:
    - [5.11, -0.598]
    - [3.785, 1.213]
    - [3.542, 1.036]
    - [4.868, -0.775]
  - type: ellipse
    center: [1.564, 2.667]
    radii: [0.642, 0.58]
    angle: 0.954
- name: s101-stress-large-0
  start: {x: 0.0, y: 0.0}
  goal: {x: 1.18, y: 9.299}
  obstacles:
  - type: circle
    center: [0.961, 5.428]
    radius: 1.89
  - type: circle
    center: [1.943, 4.052]
    radius: 1.759
  - type: circle
    center: [-0.95, 3.022]
    radius: 1.666
- name: s101-stress-large-1
  start: {x: 0.0, y: 0.0}
  goal: {x: 8.409, y: 6.618}
  obstacles:
  - type: circle
    center: [2.544, 3.486]
    radius: 1.539
  - type: circle
    center: [2.037, 2.709]
    radius: 2.072
- name: s101-stress-large-2
  start: {x: 0.0, y: 0.0}
  goal: {x: 2.208, y: 9.252}
  obstacles:
  - type: circle
    center: [2.568, 5.829]
    radius: 2.035
  - type: circle
    center: [0.375, 3.967]
    radius: 1.412
- name: s101-stress-large-3
  start: {x: 0.0, y: 0.0}
  goal: {x: 9.451, y: 2.285}
  obstacles:
  - type: circle
    center: [5.725, 1.168]
    radius: 2.093
  - type: circle
    center: [5.99, 2.589]
    radius: 2.11
- name: s101-stress-large-4
  start: {x: 0.0, y: 0.0}
  goal: {x: 8.345, y: 2.021}
  obstacles:
  - type: circle
    center: [4.642, 0.021]
    radius: 1.784
  - type: circle
    center: [5.925, 0.714]
    radius: 1.733
  - type: circle
    center: [3.423, 2.193]
    radius: 1.687
- name: s101-stress-trap-0
  start: {x: 0.0, y: 0.0}
  goal: {x: 5.693, y: 8.14}
  obstacles:
  - type: polygon
    vertices:
    - [5.014, 4.123]
    - [2.113, 6.152]
    - [1.941, 5.907]
    - [4.842, 3.878]
  - type: polygon
    vertices:
    - [3.634, 2.151]
    - [4.928, 4.001]
    - [4.682, 4.172]
    - [3.388, 2.323]
  - type: polygon
    vertices:
    - [0.979, 4.008]
    - [2.273, 5.858]
    - [2.027, 6.029]
    - [0.733, 4.18]
  - type: ellipse
    center: [6.518, 1.239]
    radii: [0.348, 0.259]
    angle: 0.861
  - type: ellipse
    center: [3.624, 7.915]
    radii: [0.525, 0.58]
    angle: -1.352
- name: s101-stress-trap-1
  start: {x: 0.0, y: 0.0}
  goal: {x: 5.24, y: 7.975}
  obstacles:
  - type: polygon
    vertices:
    - [4.889, 4.296]
    - [1.869, 6.281]
    - [1.704, 6.03]
    - [4.725, 4.046]
  - type: polygon
    vertices:
    - [3.743, 2.551]
    - [4.807, 4.171]
    - [4.556, 4.336]
    - [3.492, 2.716]
  - type: polygon
    vertices:
    - [0.973, 4.371]
    - [2.037, 5.991]
    - [1.786, 6.156]
    - [0.722, 4.536]
  - type: polygon
    vertices:
    - [7.228, 5.183]
    - [5.913, 4.524]
    - [5.976, 4.347]
    - [7.036, 4.467]
    - [7.247, 4.335]
    - [7.388, 4.586]
- name: s101-stress-trap-2
  start: {x: 0.0, y: 0.0}
  goal: {x: 9.374, y: 2.248}
  obstacles:
  - type: polygon
    vertices:
    - [5.987, 0.172]
    - [5.181, 3.531]
    - [4.889, 3.461]
    - [5.695, 0.102]
  - type: polygon
    vertices:
    - [3.709, -0.374]
    - [5.841, 0.137]
    - [5.771, 0.429]
    - [3.639, -0.082]
  - type: polygon
    vertices:
    - [2.973, 2.693]
    - [5.105, 3.204]
    - [5.035, 3.496]
    - [2.904, 2.985]
  - type: circle
    center: [2.605, 8.194]
    radius: 0.932
  - type: ellipse
    center: [8.317, 4.236]
    radii: [1.055, 0.433]
    angle: 1.004
- name: s101-stress-trap-3
  start: {x: 0.0, y: 0.0}
  goal: {x: 9.436, y: 3.409}
  obstacles:
  - type: polygon
    vertices:
    - [6.689, 0.203]
    - [5.554, 3.346]
    - [5.272, 3.244]
    - [6.407, 0.101]
  - type: polygon
    vertices:
    - [4.647, -0.534]
    - [6.548, 0.152]
    - [6.446, 0.434]
    - [4.545, -0.252]
  - type: polygon
    vertices:
    - [3.614, 2.326]
    - [5.515, 3.013]
    - [5.413, 3.295]
    - [3.512, 2.609]
  - type: ellipse
    center: [3.198, 2.958]
    radii: [0.878, 0.71]
    angle: 0.339
- name: s101-stress-trap-4
  start: {x: 0.0, y: 0.0}
  goal: {x: 9.485, y: 0.25}
  obstacles:
  - type: polygon
    vertices:
    - [5.264, -1.873]
    - [5.168, 1.752]
    - [4.868, 1.744]
    - [4.964, -1.881]
  - type: polygon
    vertices:
    - [2.637, -1.943]
    - [5.114, -1.877]
    - [5.106, -1.577]
    - [2.629, -1.643]
  - type: polygon
    vertices:
    - [2.549, 1.383]
    - [5.026, 1.448]
    - [5.018, 1.748]
    - [2.541, 1.683]
  - type: circle
    center: [1.067, 6.454]
    radius: 0.44
  - type: ellipse
    center: [6.186, 3.531]
    radii: [0.921, 0.553]
    angle: 0.885
- name: s102-stress-behind-0
  start: {x: 0.0, y: 0.0, heading: -1.774}
  goal: {x: 1.575, y: 10.028}
  obstacles:
  - type: ellipse
    center: [6.707, 1.907]
    radii: [0.53, 0.306]
    angle: -0.043
  - type: ellipse
    center: [2.589, 8.634]
    radii: [0.513, 0.763]
    angle: 0.868
  - type: circle
    center: [1.248, 8.129]
    radius: 0.838
  - type: polygon
    vertices:
    - [7.001, 6.863]
    - [5.024, 6.011]
    - [6.647, 5.838]
  - type: ellipse
    center: [5.83, 6.693]
    radii: [0.486, 0.714]
    angle: 0.078
  - type: ellipse
    center: [7.741, 6.947]
    radii: [0.338, 0.637]
    angle: -1.258
- name: s102-stress-behind-1
  start: {x: 0.0, y: 0.0, heading: 2.436}
  goal: {x: 6.079, y: 5.602}
  obstacles:
  - type: polygon
    vertices:
    - [4.798, 5.322]
    - [4.695, 5.265]
    - [4.581, 5.013]
    - [4.746, 4.446]
    - [4.939, 4.47]
    - [5.179, 4.542]
  - type: ellipse
    center: [4.905, 4.417]
    radii: [0.508, 0.565]
    angle: -1.45
  - type: circle
    center: [7.679, 2.076]
    radius: 0.613
  - type: polygon
    vertices:
    - [2.275, 6.183]
    - [1.62, 6.6]
    - [1.61, 5.215]
  - type: polygon
    vertices:
    - [1.325, 3.638]
    - [0.882, 3.364]
    - [0.787, 3.212]
    - [0.978, 2.345]
    - [0.917, 2.247]
    - [2.063, 2.338]
  - type: ellipse
    center: [4.213, 4.189]
    radii: [0.8, 0.253]
    angle: -0.689
- name: s102-stress-behind-2
  start: {x: 0.0, y: 0.0, heading: 3.087}
  goal: {x: 0.529, y: 8.125}
  obstacles:
  - type: polygon
    vertices:
    - [7.622, 1.714]
    - [7.436, 1.885]
    - [7.365, 1.922]
    - [7.313, 1.899]
    - [7.13, 1.895]
    - [7.098, 1.804]
    - [7.531, 1.329]
  - type: ellipse
    center: [6.276, 2.129]
    radii: [0.588, 0.398]
    angle: 1.323
  - type: ellipse
    center: [7.306, 7.242]
    radii: [0.673, 0.728]
    angle: -0.305
  - type: circle
    center: [4.29, 3.375]
    radius: 0.549
  - type: ellipse
    center: [4.425, 2.682]
    radii: [0.821, 0.231]
    angle: 0.813
  - type: polygon
    vertices:
    - [8.768, 4.478]
    - [8.761, 4.755]
    - [7.688, 5.226]
    - [7.762, 3.484]
    - [8.457, 3.781]
- name: s102-stress-behind-3
  start: {x: 0.0, y: 0.0, heading: 2.373}
  goal: {x: 8.29, y: 4.56}
  obstacles:
  - type: circle
    center: [5.125, 5.264]
    radius: 0.905
  - type: circle
    center: [4.834, 8.575]
    radius: 0.622
  - type: ellipse
    center: [5.474, 3.593]
    radii: [0.84, 0.383]
    angle: -0.264
  - type: ellipse
    center: [2.493, 2.652]
    radii: [1.142, 0.269]
    angle: 1.171
  - type: polygon
    vertices:
    - [8.399, 7.15]
    - [7.832, 7.827]
    - [7.693, 7.771]
    - [7.599, 7.591]
    - [7.415, 7.666]
    - [8.184, 6.82]
  - type: ellipse
    center: [2.813, 6.948]
    radii: [0.973, 0.729]
    angle: -0.057
- name: s102-stress-behind-4
  start: {x: 0.0, y: 0.0, heading: -1.155}
  goal: {x: 7.006, y: 7.123}
  obstacles:
  - type: polygon
    vertices:
    - [2.512, 7.06]
    - [2.331, 5.924]
    - [3.953, 6.051]
    - [3.802, 6.118]
  - type: polygon
    vertices:
    - [2.024, 6.183]
    - [1.642, 6.328]
    - [1.324, 6.125]
    - [1.228, 6.068]
    - [2.135, 5.717]
  - type: circle
    center: [4.437, 5.45]
    radius: 0.913
  - type: ellipse
    center: [3.811, 8.902]
    radii: [0.8, 0.237]
    angle: -0.001
  - type: circle
    center: [7.309, 1.647]
    radius: 0.55
  - type: circle
    center: [4.39, 3.998]
    radius: 0.868
- name: s102-stress-corridor-0
  start: {x: 0.0, y: 0.0}
  goal: {x: 6.166, y: 7.83}
  obstacles:
  - type: polygon
    vertices:
    - [2.103, 1.418]
    - [5.196, 5.346]
    - [4.96, 5.532]
    - [1.867, 1.604]
  - type: polygon
    vertices:
    - [0.838, 2.414]
    - [3.931, 6.343]
    - [3.695, 6.528]
    - [0.602, 2.6]
  - type: polygon
    vertices:
    - [6.099, 1.644]
    - [3.742, 3.5]
    - [3.557, 3.264]
    - [5.914, 1.408]
  - type: polygon
    vertices:
    - [2.241, 4.682]
    - [-0.116, 6.538]
    - [-0.301, 6.302]
    - [2.056, 4.446]
- name: s102-stress-corridor-1
  start: {x: 0.0, y: 0.0}
  goal: {x: 6.132, y: 6.569}
  obstacles:
  - type: polygon
    vertices:
    - [1.742, 0.649]
    - [5.154, 4.304]
    - [4.935, 4.509]
    - [1.523, 0.854]
  - type: polygon
    vertices:
    - [0.291, 2.004]
    - [3.703, 5.659]
    - [3.484, 5.863]
    - [0.072, 2.208]
  - type: polygon
    vertices:
    - [5.743, 0.539]
    - [3.55, 2.587]
    - [3.346, 2.367]
    - [5.539, 0.32]
  - type: polygon
    vertices:
    - [1.88, 4.145]
    - [-0.313, 6.193]
    - [-0.517, 5.973]
    - [1.676, 3.926]
- name: s102-stress-corridor-2
  start: {x: 0.0, y: 0.0}
  goal: {x: 0.611, y: 8.283}
  obstacles:
  - type: polygon
    vertices:
    - [1.805, 1.716]
    - [2.173, 6.702]
    - [1.874, 6.724]
    - [1.506, 1.738]
  - type: polygon
    vertices:
    - [-0.123, 1.858]
    - [0.245, 6.844]
    - [-0.054, 6.866]
    - [-0.422, 1.88]
  - type: polygon
    vertices:
    - [4.992, 4.138]
    - [2.0, 4.358]
    - [1.978, 4.059]
    - [4.97, 3.839]
  - type: polygon
    vertices:
    - [-0.227, 4.523]
    - [-3.219, 4.743]
    - [-3.241, 4.444]
    - [-0.249, 4.224]
- name: s102-stress-corridor-3
  start: {x: 0.0, y: 0.0}
  goal: {x: 5.372, y: 7.32}
  obstacles:
  - type: polygon
    vertices:
    - [1.454, 1.263]
    - [4.412, 5.294]
    - [4.17, 5.472]
    - [1.212, 1.441]
  - type: polygon
    vertices:
    - [0.161, 2.212]
    - [3.119, 6.243]
    - [2.877, 6.42]
    - [-0.081, 2.389]
  - type: polygon
    vertices:
    - [5.44, 1.625]
    - [3.021, 3.4]
    - [2.844, 3.158]
    - [5.262, 1.383]
  - type: polygon
    vertices:
    - [1.487, 4.526]
    - [-0.932, 6.301]
    - [-1.109, 6.059]
    - [1.309, 4.284]
- name: s102-stress-corridor-4
  start: {x: 0.0, y: 0.0}
  goal: {x: 9.192, y: 3.992}
  obstacles:
  - type: polygon
    vertices:
    - [1.899, -0.317]
    - [6.485, 1.675]
    - [6.366, 1.95]
    - [1.78, -0.041]
  - type: polygon
    vertices:
    - [1.148, 1.413]
    - [5.734, 3.405]
    - [5.615, 3.68]
    - [1.028, 1.689]
  - type: polygon
    vertices:
    - [5.525, -2.013]
    - [4.33, 0.739]
    - [4.055, 0.62]
    - [5.25, -2.132]
  - type: polygon
    vertices:
    - [3.459, 2.744]
    - [2.264, 5.496]
    - [1.989, 5.376]
    - [3.184, 2.625]
- name: s102-stress-dense-0
  start: {x: 0.0, y: 0.0}
  goal: {x: 10.624, y: 1.451}
  obstacles:
  - type: ellipse
    center: [2.548, 7.195]
    radii: [0.467, 0.656]
    angle: -1.043
  - type: circle
    center: [6.597, 8.48]
    radius: 0.776
  - type: polygon
    vertices:
    - [5.362, 3.604]
    - [4.778, 3.251]
    - [5.242, 2.736]
    - [5.513, 2.975]
    - [5.666, 3.025]
  - type: circle
    center: [6.694, 7.109]
    radius: 0.421
  - type: ellipse
    center: [5.93, 7.084]
    radii: [0.6, 0.487]
    angle: -0.408
  - type: polygon
    vertices:
    - [3.004, 2.727]
    - [2.265, 3.442]
    - [1.917, 3.563]
    - [1.357, 2.294]
    - [1.437, 2.289]
  - type: circle
    center: [7.596, 2.933]
    radius: 0.657
  - type: circle
    center: [1.858, 1.884]
    radius: 0.758
  - type: ellipse
    center: [7.541, 7.047]
    radii: [0.692, 0.694]
    angle: -0.683
  - type: polygon
    vertices:
    - [5.223, 2.52]
    - [4.201, 3.096]
    - [4.342, 1.701]
    - [4.953, 2.117]
- name: s102-stress-dense-1
  start: {x: 0.0, y: 0.0}
  goal: {x: 9.887, y: 2.215}
  obstacles:
  - type: polygon
    vertices:
    - [3.111, 3.375]
    - [2.973, 3.376]
    - [2.762, 3.446]
    - [2.761, 3.303]
    - [2.755, 2.836]
    - [3.181, 2.756]
    - [3.331, 2.972]
  - type: circle
    center: [1.174, 3.805]
    radius: 0.75
  - type: polygon
    vertices:
    - [7.045, 4.721]
    - [6.738, 4.852]
    - [6.175, 4.137]
    - [6.867, 3.602]
    - [7.1, 3.755]
    - [7.254, 3.969]
  - type: circle
    center: [4.696, 2.74]
    radius: 0.464
  - type: polygon
    vertices:
    - [7.002, 3.653]
    - [7.002, 3.694]
    - [6.385, 3.674]
    - [6.247, 2.733]
    - [6.466, 2.565]
    - [7.575, 2.779]
    - [7.528, 3.083]
  - type: ellipse
    center: [8.084, 4.937]
    radii: [0.803, 0.731]
    angle: -0.997
  - type: ellipse
    center: [5.642, 5.304]
    radii: [0.905, 0.514]
    angle: 1.159
  - type: polygon
    vertices:
    - [3.473, 1.913]
    - [3.254, 2.039]
    - [2.635, 2.346]
    - [2.469, 2.266]
    - [2.578, 2.107]
    - [2.724, 1.242]
  - type: ellipse
    center: [8.372, 5.21]
    radii: [0.667, 0.457]
    angle: 0.701
  - type: circle
    center: [2.282, 2.386]
    radius: 0.932
- name: s102-stress-dense-2
  start: {x: 0.0, y: 0.0}
  goal: {x: 8.101, y: 0.477}
  obstacles:
  - type: circle
    center: [6.48, 8.446]
    radius: 0.749
  - type: polygon
    vertices:
    - [2.334, 5.193]
    - [2.392, 5.203]
    - [0.978, 5.888]
    - [1.229, 4.559]
  - type: polygon
    vertices:
    - [3.529, 5.822]
    - [3.43, 6.15]
    - [2.792, 5.73]
    - [2.787, 5.563]
    - [2.848, 5.583]
  - type: polygon
    vertices:
    - [3.386, 1.725]
    - [3.259, 1.936]
    - [3.05, 1.942]
    - [2.139, 1.441]
    - [2.141, 1.125]
  - type: polygon
    vertices:
    - [7.294, 4.28]
    - [6.894, 4.601]
    - [6.638, 4.912]
    - [6.495, 5.052]
    - [6.665, 3.559]
    - [6.961, 3.893]
    - [7.001, 3.895]
  - type: circle
    center: [2.756, 6.299]
    radius: 0.899
  - type: polygon
    vertices:
    - [4.131, 8.024]
    - [3.602, 8.565]
    - [3.283, 8.617]
    - [3.134, 8.817]
    - [3.229, 7.0]
  - type: ellipse
    center: [5.532, 7.29]
    radii: [0.723, 0.374]
    angle: 0.781
  - type: circle
    center: [3.515, 8.21]
    radius: 0.499
  - type: circle
    center: [3.012, 3.822]
    radius: 0.627
  - type: polygon
    vertices:
    - [3.491, 7.845]
    - [3.35, 7.936]
    - [2.328, 7.867]
    - [3.013, 6.493]
    - [3.422, 6.782]
  - type: circle
    center: [5.785, 1.336]
    radius: 0.767
- name: s102-stress-dense-3
  start: {x: 0.0, y: 0.0}
  goal: {x: 2.098, y: 10.792}
  obstacles:
  - type: polygon
    vertices:
    - [7.957, 9.127]
    - [7.513, 8.055]
    - [7.599, 7.68]
    - [8.183, 7.626]
  - type: polygon
    vertices:
    - [7.926, 4.967]
    - [6.851, 5.172]
    - [6.683, 4.946]
    - [7.31, 4.126]
    - [7.542, 4.167]
    - [7.576, 4.286]
    - [7.877, 4.245]
  - type: polygon
    vertices:
    - [4.038, 7.095]
    - [3.819, 6.585]
    - [3.799, 6.41]
    - [4.289, 6.368]
  - type: circle
    center: [6.137, 5.159]
    radius: 0.375
  - type: ellipse
    center: [7.794, 8.806]
    radii: [0.625, 0.354]
    angle: 0.302
  - type: circle
    center: [3.157, 2.029]
    radius: 0.649
  - type: ellipse
    center: [5.727, 2.509]
    radii: [0.997, 0.352]
    angle: -1.19
  - type: polygon
    vertices:
    - [5.432, 8.952]
    - [4.718, 8.918]
    - [4.865, 7.565]
  - type: polygon
    vertices:
    - [3.221, 5.01]
    - [2.733, 3.923]
    - [3.116, 3.77]
    - [3.416, 4.091]
  - type: ellipse
    center: [4.926, 3.153]
    radii: [0.438, 0.771]
    angle: 0.514
  - type: ellipse
    center: [6.078, 7.426]
    radii: [0.635, 0.255]
    angle: 1.142
- name: s102-stress-dense-4
  start: {x: 0.0, y: 0.0}
  goal: {x: 6.821, y: 5.02}
  obstacles:
  - type: ellipse
    center: [6.751, 8.301]
    radii: [0.569, 0.491]
    angle: -1.492
  - type: ellipse
    center: [1.526, 7.202]
    radii: [1.016, 0.312]
    angle: 0.583
  - type: circle
    center: [2.33, 2.573]
    radius: 0.51
  - type: ellipse
    center: [3.8, 8.443]
    radii: [0.892, 0.792]
    angle: -1.549
  - type: ellipse
    center: [3.46, 3.954]
    radii: [1.117, 0.338]
    angle: 0.245
  - type: polygon
    vertices:
    - [3.099, 7.038]
    - [2.395, 8.096]
    - [1.897, 7.985]
    - [2.088, 6.07]
    - [3.132, 6.273]
  - type: ellipse
    center: [3.025, 2.167]
    radii: [1.178, 0.606]
    angle: 0.129
  - type: circle
    center: [6.96, 7.981]
    radius: 0.953
  - type: polygon
    vertices:
    - [4.57, 5.121]
    - [3.82, 5.119]
    - [3.288, 4.552]
    - [4.858, 4.045]
  - type: polygon
    vertices:
    - [5.76, 1.281]
    - [5.786, 0.81]
    - [6.815, 0.619]
    - [7.324, 1.16]
- name: s102-stress-gap-0
  start: {x: 0.0, y: 0.0}
  goal: {x: 8.632, y: 6.159}
  obstacles:
  - type: polygon
    vertices:
    - [3.153, 4.495]
    - [2.182, 5.856]
    - [1.937, 5.682]
    - [2.908, 4.321]
  - type: polygon
    vertices:
    - [6.247, 0.158]
    - [3.936, 3.398]
    - [3.691, 3.224]
    - [6.003, -0.016]
  - type: ellipse
    center: [2.021, 1.418]
    radii: [1.128, 0.506]
    angle: 0.908
- name: s102-stress-gap-1
  start: {x: 0.0, y: 0.0}
  goal: {x: 0.628, y: 8.374}
  obstacles:
  - type: polygon
    vertices:
    - [-0.901, 4.834]
    - [-3.135, 5.001]
    - [-3.157, 4.702]
    - [-0.924, 4.535]
  - type: polygon
    vertices:
    - [3.846, 4.478]
    - [0.435, 4.734]
    - [0.413, 4.434]
    - [3.823, 4.179]
- name: s102-stress-gap-2
  start: {x: 0.0, y: 0.0}
  goal: {x: 3.935, y: 9.066}
  obstacles:
  - type: polygon
    vertices:
    - [2.662, 4.399]
    - [-1.182, 6.068]
    - [-1.301, 5.792]
    - [2.543, 4.124]
  - type: polygon
    vertices:
    - [5.239, 3.281]
    - [3.972, 3.831]
    - [3.852, 3.555]
    - [5.12, 3.005]
  - type: ellipse
    center: [1.479, 5.048]
    radii: [0.717, 0.585]
    angle: -0.446
  - type: circle
    center: [3.729, 4.147]
    radius: 0.674
- name: s102-stress-gap-3
  start: {x: 0.0, y: 0.0}
  goal: {x: 9.734, y: 1.764}
  obstacles:
  - type: polygon
    vertices:
    - [5.139, 0.167]
    - [4.381, 4.351]
    - [4.086, 4.297]
    - [4.844, 0.114]
  - type: polygon
    vertices:
    - [5.629, -2.537]
    - [5.397, -1.257]
    - [5.102, -1.311]
    - [5.334, -2.59]
  - type: polygon
    vertices:
    - [7.647, 1.802]
    - [7.527, 1.476]
    - [7.933, 1.252]
    - [8.154, 1.094]
    - [8.398, 1.32]
  - type: polygon
    vertices:
    - [3.863, 5.882]
    - [3.436, 6.515]
    - [2.495, 6.221]
    - [2.627, 5.043]
    - [3.483, 5.226]
- name: s102-stress-gap-4
  start: {x: 0.0, y: 0.0}
  goal: {x: 1.126, y: 9.42}
  obstacles:
  - type: polygon
    vertices:
    - [-1.22, 5.496]
    - [-2.845, 5.69]
    - [-2.88, 5.392]
    - [-1.255, 5.198]
  - type: polygon
    vertices:
    - [4.106, 4.859]
    - [0.112, 5.336]
    - [0.077, 5.039]
    - [4.07, 4.561]
  - type: polygon
    vertices:
    - [5.802, 2.432]
    - [5.571, 2.628]
    - [4.991, 2.026]
    - [5.34, 1.734]
  - type: polygon
    vertices:
    - [4.061, 6.859]
    - [2.8, 6.582]
    - [3.321, 5.756]
- name: s102-stress-large-0
  start: {x: 0.0, y: 0.0}
  goal: {x: 2.34, y: 10.188}
  obstacles:
  - type: circle
    center: [-0.293, 3.363]
    radius: 1.473
  - type: circle
    center: [0.723, 3.093]
    radius: 1.742
  - type: circle
    center: [0.652, 6.954]
    radius: 1.658
- name: s102-stress-large-1
  start: {x: 0.0, y: 0.0}
  goal: {x: 8.171, y: 5.583}
  obstacles:
  - type: circle
    center: [2.563, 1.993]
    radius: 1.823
  - type: circle
    center: [5.182, 2.029]
    radius: 1.511
  - type: circle
    center: [4.212, 1.168]
    radius: 2.053
- name: s102-stress-large-2
  start: {x: 0.0, y: 0.0}
  goal: {x: 0.082, y: 10.612}
  obstacles:
  - type: circle
    center: [1.124, 4.528]
    radius: 1.69
  - type: circle
    center: [-0.445, 4.899]
    radius: 2.029
  - type: circle
    center: [0.075, 3.453]
    radius: 1.486
- name: s102-stress-large-3
  start: {x: 0.0, y: 0.0}
  goal: {x: 1.088, y: 10.766}
  obstacles:
  - type: circle
    center: [0.639, 3.953]
    radius: 2.123
  - type: circle
    center: [1.172, 6.711]
    radius: 1.539
  - type: circle
    center: [0.036, 6.725]
    radius: 1.868
- name: s102-stress-large-4
  start: {x: 0.0, y: 0.0}
  goal: {x: 10.339, y: 3.699}
  obstacles:
  - type: circle
    center: [6.517, 3.375]
    radius: 1.967
  - type: circle
    center: [4.436, 2.185]
    radius: 1.892
- name: s102-stress-trap-0
  start: {x: 0.0, y: 0.0}
  goal: {x: 1.72, y: 8.639}
  obstacles:
  - type: polygon
    vertices:
    - [2.691, 4.528]
    - [-0.695, 5.202]
    - [-0.754, 4.908]
    - [2.632, 4.234]
  - type: polygon
    vertices:
    - [2.309, 2.607]
    - [2.662, 4.381]
    - [2.368, 4.439]
    - [2.014, 2.665]
  - type: polygon
    vertices:
    - [-0.783, 3.222]
    - [-0.43, 4.996]
    - [-0.724, 5.055]
    - [-1.078, 3.281]
  - type: polygon
    vertices:
    - [3.273, 6.021]
    - [1.838, 4.85]
    - [3.143, 5.041]
- name: s102-stress-trap-1
  start: {x: 0.0, y: 0.0}
  goal: {x: 8.048, y: 0.954}
  obstacles:
  - type: polygon
    vertices:
    - [5.212, -0.441]
    - [4.847, 2.635]
    - [4.549, 2.6]
    - [4.914, -0.476]
  - type: polygon
    vertices:
    - [2.912, -0.713]
    - [5.063, -0.459]
    - [5.028, -0.161]
    - [2.877, -0.416]
  - type: polygon
    vertices:
    - [2.583, 2.065]
    - [4.734, 2.32]
    - [4.698, 2.618]
    - [2.548, 2.363]
- name: s102-stress-trap-2
  start: {x: 0.0, y: 0.0}
  goal: {x: 0.496, y: 10.025}
  obstacles:
  - type: polygon
    vertices:
    - [2.288, 5.746]
    - [-1.174, 5.917]
    - [-1.189, 5.617]
    - [2.273, 5.446]
  - type: polygon
    vertices:
    - [2.165, 3.258]
    - [2.28, 5.596]
    - [1.981, 5.611]
    - [1.865, 3.272]
  - type: polygon
    vertices:
    - [-0.997, 3.414]
    - [-0.882, 5.752]
    - [-1.181, 5.767]
    - [-1.297, 3.429]
  - type: circle
    center: [4.263, 7.46]
    radius: 0.675
  - type: polygon
    vertices:
    - [7.655, 2.861]
    - [7.363, 1.669]
    - [9.087, 1.63]
- name: s102-stress-trap-3
  start: {x: 0.0, y: 0.0}
  goal: {x: 9.579, y: 1.748}
  obstacles:
  - type: polygon
    vertices:
    - [5.779, -1.185]
    - [5.143, 2.298]
    - [4.848, 2.244]
    - [5.484, -1.239]
  - type: polygon
    vertices:
    - [3.494, -1.602]
    - [5.631, -1.212]
    - [5.577, -0.917]
    - [3.441, -1.307]
  - type: polygon
    vertices:
    - [2.913, 1.586]
    - [5.05, 1.976]
    - [4.996, 2.271]
    - [2.859, 1.881]
  - type: circle
    center: [3.684, 3.365]
    radius: 0.496
- name: s102-stress-trap-4
  start: {x: 0.0, y: 0.0}
  goal: {x: 1.594, y: 10.533}
  obstacles:
  - type: polygon
    vertices:
    - [3.163, 6.492]
    - [-0.24, 7.007]
    - [-0.285, 6.711]
    - [3.118, 6.196]
  - type: polygon
    vertices:
    - [2.778, 3.949]
    - [3.14, 6.344]
    - [2.844, 6.389]
    - [2.481, 3.994]
  - type: polygon
    vertices:
    - [-0.328, 4.419]
    - [0.034, 6.814]
    - [-0.262, 6.859]
    - [-0.625, 4.464]
  - type: polygon
    vertices:
    - [1.627, 2.062]
    - [1.597, 1.597]
    - [1.766, 1.075]
    - [2.686, 1.379]
- name: s103-stress-behind-0
  start: {x: 0.0, y: 0.0, heading: -2.077}
  goal: {x: 8.917, y: 1.324}
  obstacles:
  - type: ellipse
    center: [4.632, 6.356]
    radii: [1.159, 0.785]
    angle: 0.594
  - type: circle
    center: [6.051, 5.19]
    radius: 0.664
  - type: ellipse
    center: [1.971, 7.579]
    radii: [0.879, 0.304]
    angle: 0.047
  - type: polygon
    vertices:
    - [6.863, 5.521]
    - [6.101, 5.717]
    - [6.765, 4.969]
    - [6.822, 4.934]
  - type: polygon
    vertices:
    - [3.004, 7.886]
    - [3.163, 7.269]
    - [3.205, 7.215]
    - [3.259, 7.314]
    - [3.297, 7.394]
    - [3.496, 7.548]
  - type: circle
    center: [6.751, 6.134]
    radius: 0.829
- name: s103-stress-behind-1
  start: {x: 0.0, y: 0.0, heading: 3.103}
  goal: {x: 3.075, y: 10.391}
  obstacles:
  - type: ellipse
    center: [6.45, 3.857]
    radii: [1.016, 0.613]
    angle: -0.024
  - type: circle
    center: [3.218, 7.528]
    radius: 0.556
  - type: polygon
    vertices:
    - [8.498, 8.677]
    - [8.901, 8.34]
    - [9.505, 8.74]
  - type: circle
    center: [5.086, 8.577]
    radius: 0.914
  - type: polygon
    vertices:
    - [7.525, 6.83]
    - [6.255, 7.446]
    - [5.77, 6.569]
    - [5.929, 6.46]
    - [5.895, 6.004]
    - [7.485, 6.665]
  - type: polygon
    vertices:
    - [1.516, 7.018]
    - [1.494, 7.123]
    - [0.847, 7.021]
    - [0.892, 6.756]
    - [0.784, 6.594]
- name: s103-stress-behind-2
  start: {x: 0.0, y: 0.0, heading: 2.862}
  goal: {x: 9.87, y: 3.238}
  obstacles:
  - type: ellipse
    center: [5.886, 8.306]
    radii: [0.771, 0.755]
    angle: -0.275
  - type: circle
    center: [4.225, 5.447]
    radius: 0.893
  - type: polygon
    vertices:
    - [3.954, 8.131]
    - [3.849, 7.952]
    - [3.783, 7.889]
    - [3.844, 7.752]
    - [4.074, 7.251]
    - [4.151, 7.262]
    - [4.48, 7.252]
  - type: circle
    center: [7.961, 3.837]
    radius: 0.733
  - type: circle
    center: [2.101, 2.56]
    radius: 0.812
  - type: circle
    center: [3.707, 4.009]
    radius: 0.774
- name: s103-stress-behind-3
  start: {x: 0.0, y: 0.0, heading: -2.025}
  goal: {x: 8.451, y: 1.513}
  obstacles:
  - type: polygon
    vertices:
    - [6.084, 2.869]
    - [6.106, 2.513]
    - [6.284, 2.394]
    - [6.585, 2.456]
    - [6.81, 2.531]
    - [6.803, 2.739]
  - type: polygon
    vertices:
    - [1.342, 4.761]
    - [1.248, 4.571]
    - [2.212, 3.712]
    - [2.27, 3.889]
    - [2.436, 4.009]
  - type: ellipse
    center: [7.625, 4.752]
    radii: [0.681, 0.595]
    angle: -1.42
  - type: circle
    center: [8.737, 7.049]
    radius: 0.862
  - type: circle
    center: [3.174, 4.388]
    radius: 0.399
  - type: circle
    center: [5.351, 3.108]
    radius: 0.68
- name: s103-stress-behind-4
  start: {x: 0.0, y: 0.0, heading: -2.906}
  goal: {x: 9.895, y: 4.166}
  obstacles:
  - type: ellipse
    center: [2.294, 8.465]
    radii: [1.137, 0.247]
    angle: -1.218
  - type: ellipse
    center: [4.439, 4.197]
    radii: [1.048, 0.431]
    angle: 0.962
  - type: ellipse
    center: [7.252, 1.378]
    radii: [0.526, 0.65]
    angle: 0.893
  - type: circle
    center: [7.3, 8.642]
    radius: 0.653
  - type: polygon
    vertices:
    - [7.208, 5.365]
    - [5.418, 4.409]
    - [5.6, 4.429]
    - [6.443, 3.962]
    - [6.946, 4.3]
    - [7.243, 4.282]
    - [7.112, 4.555]
  - type: ellipse
    center: [2.63, 4.808]
    radii: [0.384, 0.631]
    angle: 0.691
- name: s103-stress-corridor-0
  start: {x: 0.0, y: 0.0}
  goal: {x: 6.915, y: 5.961}
  obstacles:
  - type: polygon
    vertices:
    - [2.375, 0.599]
    - [6.162, 3.864]
    - [5.967, 4.091]
    - [2.179, 0.827]
  - type: polygon
    vertices:
    - [1.236, 1.921]
    - [5.023, 5.186]
    - [4.827, 5.413]
    - [1.04, 2.148]
  - type: polygon
    vertices:
    - [6.341, 0.057]
    - [4.382, 2.33]
    - [4.155, 2.134]
    - [6.114, -0.139]
  - type: polygon
    vertices:
    - [3.047, 3.879]
    - [1.088, 6.151]
    - [0.861, 5.955]
    - [2.82, 3.683]
- name: s103-stress-corridor-1
  start: {x: 0.0, y: 0.0}
  goal: {x: 7.442, y: 3.845}
  obstacles:
  - type: polygon
    vertices:
    - [1.679, -0.95]
    - [6.121, 1.345]
    - [5.984, 1.612]
    - [1.542, -0.683]
  - type: polygon
    vertices:
    - [0.868, 0.622]
    - [5.31, 2.917]
    - [5.172, 3.183]
    - [0.73, 0.888]
  - type: polygon
    vertices:
    - [5.411, -2.399]
    - [4.034, 0.267]
    - [3.767, 0.129]
    - [5.144, -2.536]
  - type: polygon
    vertices:
    - [3.084, 2.104]
    - [1.707, 4.77]
    - [1.441, 4.632]
    - [2.818, 1.967]
- name: s103-stress-corridor-2
  start: {x: 0.0, y: 0.0}
  goal: {x: 4.459, y: 7.554}
  obstacles:
  - type: polygon
    vertices:
    - [1.026, 0.865]
    - [3.568, 5.171]
    - [3.31, 5.323]
    - [0.768, 1.018]
  - type: polygon
    vertices:
    - [-0.399, 1.706]
    - [2.143, 6.012]
    - [1.885, 6.164]
    - [-0.657, 1.859]
  - type: polygon
    vertices:
    - [4.957, 1.622]
    - [2.373, 3.147]
    - [2.221, 2.889]
    - [4.804, 1.364]
  - type: polygon
    vertices:
    - [0.69, 4.141]
    - [-1.893, 5.666]
    - [-2.046, 5.407]
    - [0.538, 3.882]
- name: s103-stress-corridor-3
  start: {x: 0.0, y: 0.0}
  goal: {x: 10.536, y: 0.335}
  obstacles:
  - type: polygon
    vertices:
    - [2.73, -1.185]
    - [7.727, -1.026]
    - [7.718, -0.726]
    - [2.72, -0.885]
  - type: polygon
    vertices:
    - [2.678, 0.424]
    - [7.676, 0.583]
    - [7.666, 0.883]
    - [2.669, 0.724]
  - type: polygon
    vertices:
    - [5.474, -4.099]
    - [5.378, -1.1]
    - [5.078, -1.11]
    - [5.174, -4.108]
  - type: polygon
    vertices:
    - [5.318, 0.808]
    - [5.222, 3.807]
    - [4.922, 3.797]
    - [5.018, 0.799]
- name: s103-stress-corridor-4
  start: {x: 0.0, y: 0.0}
  goal: {x: 5.248, y: 9.517}
  obstacles:
  - type: polygon
    vertices:
    - [1.799, 1.763]
    - [4.213, 6.142]
    - [3.951, 6.287]
    - [1.536, 1.908]
  - type: polygon
    vertices:
    - [0.059, 2.723]
    - [2.474, 7.101]
    - [2.211, 7.246]
    - [-0.204, 2.868]
  - type: polygon
    vertices:
    - [5.706, 2.635]
    - [3.079, 4.084]
    - [2.934, 3.821]
    - [5.561, 2.373]
  - type: polygon
    vertices:
    - [1.076, 5.188]
    - [-1.551, 6.637]
    - [-1.696, 6.374]
    - [0.931, 4.925]
- name: s103-stress-dense-0
  start: {x: 0.0, y: 0.0}
  goal: {x: 10.415, y: 1.501}
  obstacles:
  - type: polygon
    vertices:
    - [2.621, 4.239]
    - [2.175, 4.72]
    - [1.232, 3.686]
    - [2.687, 3.945]
  - type: polygon
    vertices:
    - [8.488, 7.902]
    - [8.444, 8.02]
    - [7.87, 8.153]
    - [7.309, 7.623]
    - [8.027, 7.242]
    - [8.533, 7.398]
  - type: ellipse
    center: [2.548, 5.434]
    radii: [0.842, 0.722]
    angle: 0.473
  - type: circle
    center: [7.363, 5.081]
    radius: 0.733
  - type: ellipse
    center: [3.542, 7.555]
    radii: [0.786, 0.284]
    angle: -1.229
  - type: circle
    center: [4.626, 1.789]
    radius: 0.66
  - type: circle
    center: [8.19, 5.881]
    radius: 0.929
  - type: circle
    center: [1.974, 2.172]
    radius: 0.765
  - type: circle
    center: [7.334, 2.013]
    radius: 0.396
  - type: ellipse
    center: [3.988, 3.523]
    radii: [0.32, 0.22]
    angle: 1.427
- name: s103-stress-dense-1
  start: {x: 0.0, y: 0.0}
  goal: {x: 10.382, y: 1.586}
  obstacles:
  - type: circle
    center: [2.702, 3.887]
    radius: 0.418
  - type: polygon
    vertices:
    - [8.643, 1.472]
    - [8.335, 1.891]
    - [7.859, 2.201]
    - [6.937, 1.2]
    - [6.748, 1.131]
    - [7.036, 1.094]
  - type: circle
    center: [2.627, 1.154]
    radius: 0.844
  - type: polygon
    vertices:
    - [7.27, 5.759]
    - [7.085, 5.784]
    - [6.165, 5.564]
    - [6.315, 5.077]
    - [6.559, 4.462]
  - type: polygon
    vertices:
    - [9.315, 1.525]
    - [9.432, 1.688]
    - [8.465, 1.91]
    - [8.358, 1.312]
    - [9.049, 0.99]
    - [9.306, 1.267]
  - type: polygon
    vertices:
    - [5.799, 1.958]
    - [6.163, 0.6]
    - [6.929, 0.709]
  - type: polygon
    vertices:
    - [6.244, 7.374]
    - [5.31, 8.213]
    - [5.229, 8.018]
    - [4.993, 7.559]
    - [5.006, 7.448]
    - [5.264, 6.574]
    - [5.863, 6.553]
  - type: ellipse
    center: [3.137, 6.794]
    radii: [0.975, 0.424]
    angle: 1.468
  - type: circle
    center: [5.161, 6.078]
    radius: 0.882
  - type: polygon
    vertices:
    - [8.585, 2.86]
    - [8.235, 1.356]
    - [9.33, 1.999]
  - type: polygon
    vertices:
    - [7.223, 1.837]
    - [5.929, 1.243]
    - [6.847, 0.801]
  - type: circle
    center: [5.942, 3.423]
    radius: 0.633
  - type: polygon
    vertices:
    - [3.559, 3.436]
    - [2.999, 3.512]
    - [3.332, 2.911]
    - [3.646, 3.117]
    - [3.683, 3.15]
    - [3.629, 3.206]
  - type: polygon
    vertices:
    - [5.621, 3.934]
    - [4.503, 3.303]
    - [4.875, 2.964]
- name: s103-stress-dense-2
  start: {x: 0.0, y: 0.0}
  goal: {x: 5.283, y: 6.432}
  obstacles:
  - type: circle
    center: [8.698, 2.972]
    radius: 0.637
  - type: ellipse
    center: [1.79, 2.962]
    radii: [1.092, 0.674]
    angle: 0.026
  - type: ellipse
    center: [5.978, 2.433]
    radii: [0.617, 0.735]
    angle: 0.638
  - type: polygon
    vertices:
    - [5.205, 8.985]
    - [4.815, 8.625]
    - [4.9, 8.492]
    - [4.941, 8.288]
    - [5.713, 8.193]
  - type: polygon
    vertices:
    - [5.473, 8.334]
    - [5.257, 8.444]
    - [5.227, 8.414]
    - [4.684, 8.048]
    - [4.61, 7.986]
    - [4.705, 7.993]
    - [5.334, 7.792]
  - type: circle
    center: [1.871, 2.697]
    radius: 0.468
  - type: circle
    center: [8.353, 4.35]
    radius: 0.655
  - type: circle
    center: [8.311, 8.915]
    radius: 0.52
  - type: polygon
    vertices:
    - [2.172, 3.786]
    - [1.577, 3.918]
    - [1.397, 3.77]
    - [1.733, 3.065]
  - type: circle
    center: [6.626, 6.17]
    radius: 0.389
  - type: ellipse
    center: [6.62, 8.013]
    radii: [0.904, 0.686]
    angle: -0.65
- name: s103-stress-dense-3
  start: {x: 0.0, y: 0.0}
  goal: {x: 6.206, y: 7.98}
  obstacles:
  - type: circle
    center: [7.561, 6.089]
    radius: 0.655
  - type: polygon
    vertices:
    - [1.906, 4.261]
    - [1.732, 4.208]
    - [1.378, 3.425]
    - [1.602, 3.013]
    - [2.173, 3.111]
    - [2.201, 3.541]
  - type: polygon
    vertices:
    - [2.157, 4.082]
    - [2.032, 3.937]
    - [1.347, 3.864]
    - [2.445, 2.716]
  - type: ellipse
    center: [5.915, 1.976]
    radii: [0.747, 0.642]
    angle: -1.467
  - type: polygon
    vertices:
    - [7.341, 2.363]
    - [5.701, 2.463]
    - [5.741, 2.355]
    - [5.867, 2.104]
    - [5.983, 1.346]
    - [7.665, 2.071]
  - type: ellipse
    center: [1.38, 7.971]
    radii: [0.892, 0.668]
    angle: 0.472
  - type: polygon
    vertices:
    - [1.727, 2.343]
    - [1.642, 2.278]
    - [0.919, 2.129]
    - [0.705, 1.291]
    - [2.451, 1.412]
  - type: ellipse
    center: [6.168, 2.448]
    radii: [0.617, 0.651]
    angle: -1.246
  - type: ellipse
    center: [2.462, 4.501]
    radii: [0.357, 0.749]
    angle: -0.046
  - type: circle
    center: [2.145, 5.454]
    radius: 0.434
  - type: polygon
    vertices:
    - [3.869, 5.84]
    - [3.329, 5.895]
    - [4.76, 4.154]
    - [4.851, 4.642]
  - type: ellipse
    center: [4.794, 3.335]
    radii: [1.128, 0.363]
    angle: -0.267
- name: s103-stress-dense-4
  start: {x: 0.0, y: 0.0}
  goal: {x: 7.529, y: 3.186}
  obstacles:
  - type: ellipse
    center: [7.358, 7.57]
    radii: [0.392, 0.611]
    angle: 0.128
  - type: circle
    center: [5.055, 8.739]
    radius: 0.418
  - type: circle
    center: [4.964, 5.923]
    radius: 0.58
  - type: ellipse
    center: [3.89, 5.468]
    radii: [0.908, 0.693]
    angle: -0.742
  - type: circle
    center: [7.242, 5.903]
    radius: 0.801
  - type: ellipse
    center: [4.597, 7.779]
    radii: [0.749, 0.566]
    angle: 0.321
  - type: ellipse
    center: [3.29, 6.622]
    radii: [1.035, 0.784]
    angle: 0.11
  - type: ellipse
    center: [7.512, 5.628]
    radii: [0.863, 0.229]
    angle: -1.056
  - type: circle
    center: [7.481, 5.12]
    radius: 0.814
  - type: circle
    center: [6.275, 1.195]
    radius: 0.442
  - type: polygon
    vertices:
    - [2.771, 1.496]
    - [2.628, 1.659]
    - [1.772, 1.136]
    - [1.983, 0.684]
    - [2.335, 0.894]
    - [2.688, 1.046]
- name: s103-stress-gap-0
  start: {x: 0.0, y: 0.0}
  goal: {x: 6.721, y: 6.532}
  obstacles:
  - type: polygon
    vertices:
    - [3.9, 3.777]
    - [1.454, 6.294]
    - [1.239, 6.085]
    - [3.685, 3.568]
  - type: polygon
    vertices:
    - [6.333, 1.274]
    - [4.866, 2.783]
    - [4.651, 2.574]
    - [6.118, 1.065]
  - type: polygon
    vertices:
    - [1.804, 9.076]
    - [1.655, 9.391]
    - [0.819, 9.076]
    - [0.932, 8.651]
    - [1.887, 8.506]
- name: s103-stress-gap-1
  start: {x: 0.0, y: 0.0}
  goal: {x: 2.594, y: 9.145}
  obstacles:
  - type: polygon
    vertices:
    - [1.88, 3.584]
    - [-2.286, 4.766]
    - [-2.368, 4.477]
    - [1.798, 3.296]
  - type: polygon
    vertices:
    - [4.448, 2.856]
    - [3.151, 3.224]
    - [3.069, 2.935]
    - [4.366, 2.567]
- name: s103-stress-gap-2
  start: {x: 0.0, y: 0.0}
  goal: {x: 0.816, y: 8.593}
  obstacles:
  - type: polygon
    vertices:
    - [-1.31, 4.152]
    - [-3.105, 4.323]
    - [-3.134, 4.024]
    - [-1.338, 3.854]
  - type: polygon
    vertices:
    - [3.863, 3.661]
    - [0.226, 4.006]
    - [0.198, 3.708]
    - [3.835, 3.362]
- name: s103-stress-gap-3
  start: {x: 0.0, y: 0.0}
  goal: {x: 3.417, y: 8.009}
  obstacles:
  - type: polygon
    vertices:
    - [1.067, 3.502]
    - [-1.791, 4.721]
    - [-1.909, 4.445]
    - [0.949, 3.226]
  - type: polygon
    vertices:
    - [4.648, 1.974]
    - [2.534, 2.876]
    - [2.416, 2.6]
    - [4.53, 1.698]
- name: s103-stress-gap-4
  start: {x: 0.0, y: 0.0}
  goal: {x: 10.618, y: 0.835}
  obstacles:
  - type: polygon
    vertices:
    - [4.651, 1.543]
    - [4.469, 3.862]
    - [4.169, 3.839]
    - [4.352, 1.519]
  - type: polygon
    vertices:
    - [5.017, -3.116]
    - [4.771, 0.019]
    - [4.472, -0.005]
    - [4.718, -3.14]
  - type: ellipse
    center: [7.204, 2.695]
    radii: [0.361, 0.446]
    angle: 0.33
- name: s103-stress-large-0
  start: {x: 0.0, y: 0.0}
  goal: {x: 6.393, y: 5.428}
  obstacles:
  - type: circle
    center: [2.973, 2.904]
    radius: 2.193
  - type: circle
    center: [3.329, 2.502]
    radius: 1.868
  - type: circle
    center: [2.805, 2.479]
    radius: 1.659
- name: s103-stress-large-1
  start: {x: 0.0, y: 0.0}
  goal: {x: 0.568, y: 10.816}
  obstacles:
  - type: circle
    center: [0.684, 5.579]
    radius: 1.645
  - type: circle
    center: [1.178, 7.056]
    radius: 1.564
  - type: circle
    center: [1.638, 3.575]
    radius: 1.84
- name: s103-stress-large-2
  start: {x: 0.0, y: 0.0}
  goal: {x: 0.421, y: 9.939}
  obstacles:
  - type: circle
    center: [-0.76, 6.731]
    radius: 2.013
  - type: circle
    center: [0.931, 3.28]
    radius: 2.05
  - type: circle
    center: [1.28, 4.907]
    radius: 1.757
- name: s103-stress-large-3
  start: {x: 0.0, y: 0.0}
  goal: {x: 1.54, y: 10.865}
  obstacles:
  - type: circle
    center: [1.406, 3.666]
    radius: 1.522
  - type: circle
    center: [0.651, 7.363]
    radius: 1.652
  - type: circle
    center: [1.433, 6.929]
    radius: 1.557
- name: s103-stress-large-4
  start: {x: 0.0, y: 0.0}
  goal: {x: 9.466, y: 1.225}
  obstacles:
  - type: circle
    center: [6.075, 1.232]
    radius: 2.135
  - type: circle
    center: [6.004, -0.011]
    radius: 1.784
- name: s103-stress-trap-0
  start: {x: 0.0, y: 0.0}
  goal: {x: 8.235, y: 6.863}
  obstacles:
  - type: polygon
    vertices:
    - [6.127, 2.33]
    - [3.876, 5.031]
    - [3.645, 4.839]
    - [5.896, 2.138]
  - type: polygon
    vertices:
    - [4.57, 1.032]
    - [6.011, 2.234]
    - [5.819, 2.464]
    - [4.378, 1.263]
  - type: polygon
    vertices:
    - [2.511, 3.503]
    - [3.952, 4.704]
    - [3.76, 4.935]
    - [2.319, 3.733]
  - type: circle
    center: [5.122, 6.99]
    radius: 0.793
- name: s103-stress-trap-1
  start: {x: 0.0, y: 0.0}
  goal: {x: 10.106, y: 3.517}
  obstacles:
  - type: polygon
    vertices:
    - [7.349, 0.308]
    - [6.197, 3.617]
    - [5.914, 3.519]
    - [7.065, 0.21]
  - type: polygon
    vertices:
    - [5.116, -0.469]
    - [7.207, 0.259]
    - [7.109, 0.543]
    - [5.017, -0.185]
  - type: polygon
    vertices:
    - [4.063, 2.557]
    - [6.154, 3.285]
    - [6.056, 3.568]
    - [3.964, 2.84]
- name: s103-stress-trap-2
  start: {x: 0.0, y: 0.0}
  goal: {x: 6.307, y: 7.955}
  obstacles:
  - type: polygon
    vertices:
    - [4.182, 3.362]
    - [1.848, 5.212]
    - [1.662, 4.977]
    - [3.996, 3.127]
  - type: polygon
    vertices:
    - [2.755, 1.562]
    - [4.089, 3.244]
    - [3.854, 3.431]
    - [2.52, 1.749]
  - type: polygon
    vertices:
    - [0.657, 3.226]
    - [1.99, 4.908]
    - [1.755, 5.095]
    - [0.422, 3.413]
  - type: circle
    center: [6.115, 5.469]
    radius: 0.96
  - type: ellipse
    center: [7.826, 7.166]
    radii: [0.448, 0.654]
    angle: -1.223
- name: s103-stress-trap-3
  start: {x: 0.0, y: 0.0}
  goal: {x: 3.298, y: 9.407}
  obstacles:
  - type: polygon
    vertices:
    - [2.92, 4.474]
    - [-0.001, 5.498]
    - [-0.1, 5.215]
    - [2.821, 4.191]
  - type: polygon
    vertices:
    - [2.261, 2.594]
    - [2.87, 4.332]
    - [2.587, 4.432]
    - [1.978, 2.693]
  - type: polygon
    vertices:
    - [-0.377, 3.518]
    - [0.233, 5.257]
    - [-0.05, 5.356]
    - [-0.66, 3.618]
- name: s103-stress-trap-4
  start: {x: 0.0, y: 0.0}
  goal: {x: 9.813, y: 2.266}
  obstacles:
  - type: polygon
    vertices:
    - [6.043, -0.091]
    - [5.25, 3.343]
    - [4.958, 3.275]
    - [5.751, -0.159]
  - type: polygon
    vertices:
    - [4.109, -0.538]
    - [5.897, -0.125]
    - [5.829, 0.168]
    - [4.042, -0.245]
  - type: polygon
    vertices:
    - [3.384, 2.604]
    - [5.171, 3.017]
    - [5.104, 3.309]
    - [3.316, 2.896]
  - type: circle
    center: [1.565, 8.641]
    radius: 0.875
- name: train-00
  start: {x: 0.0, y: 0.0}
  goal: {x: 3.553, y: 5.761}
  obstacles: []
- name: train-01
  start: {x: 0.0, y: 0.0}
  goal: {x: 7.746, y: 7.9}
  obstacles: []
- name: train-02
  start: {x: 0.0, y: 0.0}
  goal: {x: 8.229, y: 9.362}
  obstacles: []
- name: train-03
  start: {x: 0.0, y: 0.0}
  goal: {x: 7.989, y: 0.812}
  obstacles: []
- name: train-04
  start: {x: 0.0, y: 0.0}
  goal: {x: 9.851, y: 4.918}
  obstacles: []
- name: train-05
  start: {x: 0.0, y: 0.0}
  goal: {x: 9.89, y: 0.805}
  obstacles: []
- name: train-06
  start: {x: 0.0, y: 0.0}
  goal: {x: 9.436, y: 5.894}
  obstacles: []
- name: train-07
  start: {x: 0.0, y: 0.0}
  goal: {x: 7.878, y: 4.669}
  obstacles: []
- name: train-08
  start: {x: 0.0, y: 0.0}
  goal: {x: 7.32, y: 3.902}
  obstacles: []
- name: train-09
  start: {x: 0.0, y: 0.0}
  goal: {x: 6.687, y: 2.251}
  obstacles: []
- name: train-10
  start: {x: 0.0, y: 0.0}
  goal: {x: 8.317, y: 2.788}
  obstacles:
  - type: ellipse
    center: [8.179, 4.761]
    radii: [0.636, 0.488]
    angle: 0.303
- name: train-11
  start: {x: 0.0, y: 0.0}
  goal: {x: 1.481, y: 7.859}
  obstacles:
  - type: circle
    center: [3.738, 2.705]
    radius: 0.465
- name: train-12
  start: {x: 0.0, y: 0.0}
  goal: {x: 8.689, y: 2.61}
  obstacles:
  - type: circle
    center: [8.18, 6.736]
    radius: 0.534
- name: train-13
  start: {x: 0.0, y: 0.0}
  goal: {x: 7.375, y: 8.512}
  obstacles:
  - type: circle
    center: [6.478, 5.14]
    radius: 0.352
- name: train-14
  start: {x: 0.0, y: 0.0}
  goal: {x: 5.187, y: 9.314}
  obstacles:
  - type: circle
    center: [3.757, 7.838]
    radius: 0.773
- name: train-15
  start: {x: 0.0, y: 0.0}
  goal: {x: 7.414, y: 0.254}
  obstacles:
  - type: ellipse
    center: [7.295, 5.261]
    radii: [0.72, 0.225]
    angle: -1.077
- name: train-16
  start: {x: 0.0, y: 0.0}
  goal: {x: 6.169, y: 8.664}
  obstacles:
  - type: circle
    center: [3.375, 5.305]
    radius: 0.805
- name: train-17
  start: {x: 0.0, y: 0.0}
  goal: {x: 7.387, y: 1.776}
  obstacles:
  - type: ellipse
    center: [5.624, 4.548]
    radii: [0.802, 0.474]
    angle: 1.477
- name: train-18
  start: {x: 0.0, y: 0.0}
  goal: {x: 2.906, y: 8.007}
  obstacles:
  - type: ellipse
    center: [5.743, 7.101]
    radii: [1.043, 0.738]
    angle: -0.222
- name: train-19
  start: {x: 0.0, y: 0.0}
  goal: {x: 5.329, y: 6.915}
  obstacles:
  - type: ellipse
    center: [7.225, 7.998]
    radii: [0.804, 0.519]
    angle: 1.43
- name: train-20
  start: {x: 0.0, y: 0.0}
  goal: {x: 2.894, y: 9.946}
  obstacles:
  - type: polygon
    vertices:
    - [6.736, 2.954]
    - [6.496, 3.007]
    - [6.417, 2.869]
    - [5.847, 2.796]
    - [5.889, 1.601]
    - [6.942, 1.817]
  - type: ellipse
    center: [7.23, 2.818]
    radii: [0.351, 0.337]
    angle: 0.47
- name: train-21
  start: {x: 0.0, y: 0.0}
  goal: {x: 9.577, y: 9.164}
  obstacles:
  - type: ellipse
    center: [3.257, 8.883]
    radii: [0.531, 0.24]
    angle: 0.855
  - type: polygon
    vertices:
    - [7.067, 8.287]
    - [6.404, 8.091]
    - [7.222, 7.542]
- name: train-22
  start: {x: 0.0, y: 0.0}
  goal: {x: 5.443, y: 3.299}
  obstacles:
  - type: polygon
    vertices:
    - [4.456, 6.134]
    - [4.001, 6.447]
    - [3.933, 6.425]
    - [3.518, 6.62]
    - [3.457, 6.225]
    - [3.774, 5.035]
  - type: polygon
    vertices:
    - [2.332, 2.658]
    - [1.211, 2.774]
    - [1.654, 1.397]
    - [1.783, 1.141]
- name: train-23
  start: {x: 0.0, y: 0.0}
  goal: {x: 7.397, y: 0.344}
  obstacles:
  - type: polygon
    vertices:
    - [4.908, 6.586]
    - [5.034, 6.196]
    - [5.244, 6.055]
    - [5.455, 6.205]
    - [5.582, 6.386]
  - type: circle
    center: [4.587, 2.048]
    radius: 0.578
- name: train-24
  start: {x: 0.0, y: 0.0}
  goal: {x: 2.579, y: 6.934}
  obstacles:
  - type: circle
    center: [4.794, 4.169]
    radius: 0.959
  - type: circle
    center: [7.787, 5.971]
    radius: 0.895
- name: train-25
  start: {x: 0.0, y: 0.0}
  goal: {x: 7.875, y: 6.732}
  obstacles:
  - type: circle
    center: [1.755, 2.741]
    radius: 0.41
  - type: circle
    center: [7.118, 3.337]
    radius: 0.678
- name: train-26
  start: {x: 0.0, y: 0.0}
  goal: {x: 8.762, y: 2.88}
  obstacles:
  - type: circle
    center: [8.344, 6.816]
    radius: 0.975
  - type: circle
    center: [2.386, 6.832]
    radius: 0.412
- name: train-27
  start: {x: 0.0, y: 0.0}
  goal: {x: 2.551, y: 7.499}
  obstacles:
  - type: circle
    center: [5.392, 2.953]
    radius: 0.636
  - type: circle
    center: [5.978, 5.945]
    radius: 0.579
- name: train-28
  start: {x: 0.0, y: 0.0}
  goal: {x: 5.395, y: 7.549}
  obstacles:
  - type: polygon
    vertices:
    - [4.795, 4.603]
    - [4.732, 4.715]
    - [4.586, 4.898]
    - [3.993, 4.513]
    - [3.65, 3.988]
    - [4.996, 3.092]
    - [5.206, 3.357]
  - type: ellipse
    center: [3.197, 5.746]
    radii: [0.978, 0.365]
    angle: -0.599
- name: train-29
  start: {x: 0.0, y: 0.0}
  goal: {x: 5.426, y: 6.474}
  obstacles:
  - type: circle
    center: [4.839, 8.057]
    radius: 0.309
  - type: polygon
    vertices:
    - [8.932, 7.976]
    - [8.107, 7.486]
    - [9.218, 7.161]
- name: train-30
  start: {x: 0.0, y: 0.0}
  goal: {x: 9.592, y: 3.962}
  obstacles:
  - type: ellipse
    center: [3.46, 6.139]
    radii: [0.992, 0.647]
    angle: -1.05
  - type: polygon
    vertices:
    - [3.897, 7.273]
    - [3.258, 7.673]
    - [2.994, 7.668]
    - [2.897, 7.554]
    - [3.12, 6.728]
    - [3.215, 6.8]
  - type: circle
    center: [1.64, 7.21]
    radius: 0.945
  - type: circle
    center: [7.938, 3.021]
    radius: 0.373
  - type: circle
    center: [7.347, 8.754]
    radius: 0.747
  - type: circle
    center: [8.983, 7.591]
    radius: 0.521
- name: train-31
  start: {x: 0.0, y: 0.0}
  goal: {x: 7.394, y: 5.286}
  obstacles:
  - type: polygon
    vertices:
    - [3.719, 4.764]
    - [2.837, 5.307]
    - [2.348, 4.649]
    - [3.313, 3.972]
    - [3.676, 4.507]
  - type: polygon
    vertices:
    - [4.729, 1.408]
    - [4.092, 1.59]
    - [4.663, 0.818]
  - type: ellipse
    center: [2.876, 3.012]
    radii: [1.062, 0.476]
    angle: 1.291
  - type: ellipse
    center: [7.761, 8.348]
    radii: [0.934, 0.436]
    angle: 0.608
  - type: ellipse
    center: [4.413, 3.68]
    radii: [0.544, 0.364]
    angle: 0.152
  - type: ellipse
    center: [6.111, 1.261]
    radii: [0.349, 0.561]
    angle: -1.297
- name: train-32
  start: {x: 0.0, y: 0.0}
  goal: {x: 6.245, y: 8.84}
  obstacles:
  - type: circle
    center: [3.02, 3.451]
    radius: 0.591
  - type: polygon
    vertices:
    - [4.753, 2.861]
    - [4.378, 3.204]
    - [4.179, 2.525]
  - type: ellipse
    center: [3.608, 6.891]
    radii: [0.416, 0.586]
    angle: 0.957
  - type: circle
    center: [5.281, 6.854]
    radius: 0.306
  - type: ellipse
    center: [2.858, 4.821]
    radii: [0.934, 0.242]
    angle: -0.678
  - type: ellipse
    center: [3.606, 4.413]
    radii: [0.795, 0.24]
    angle: 0.505
- name: train-33
  start: {x: 0.0, y: 0.0}
  goal: {x: 3.332, y: 6.623}
  obstacles:
  - type: circle
    center: [7.518, 8.415]
    radius: 0.374
  - type: circle
    center: [8.919, 1.704]
    radius: 0.497
  - type: polygon
    vertices:
    - [8.033, 3.455]
    - [7.24, 3.551]
    - [7.264, 3.418]
    - [7.22, 3.271]
    - [7.079, 3.272]
    - [7.024, 2.776]
    - [8.01, 2.814]
  - type: circle
    center: [4.005, 8.814]
    radius: 0.489
  - type: polygon
    vertices:
    - [5.912, 1.48]
    - [4.848, 2.329]
    - [4.596, 1.961]
    - [4.851, 0.196]
    - [5.522, 0.896]
  - type: circle
    center: [5.795, 7.984]
    radius: 0.687
- name: train-34
  start: {x: 0.0, y: 0.0}
  goal: {x: 9.279, y: 5.148}
  obstacles:
  - type: ellipse
    center: [3.804, 1.952]
    radii: [0.642, 0.672]
    angle: -0.586
  - type: polygon
    vertices:
    - [6.83, 6.515]
    - [6.765, 6.763]
    - [5.789, 6.398]
    - [5.884, 6.236]
  - type: polygon
    vertices:
    - [7.231, 4.288]
    - [6.067, 4.395]
    - [6.879, 2.95]
  - type: polygon
    vertices:
    - [5.902, 7.588]
    - [5.76, 7.804]
    - [5.684, 7.71]
    - [5.327, 6.826]
    - [5.601, 6.77]
    - [6.195, 7.03]
    - [6.255, 7.112]
  - type: circle
    center: [7.942, 1.1]
    radius: 0.556
  - type: ellipse
    center: [3.83, 8.685]
    radii: [0.393, 0.23]
    angle: -1.071
- name: train-35
  start: {x: 0.0, y: 0.0}
  goal: {x: 9.561, y: 2.06}
  obstacles:
  - type: circle
    center: [7.746, 2.802]
    radius: 0.787
  - type: polygon
    vertices:
    - [6.806, 6.859]
    - [6.745, 6.899]
    - [6.234, 6.939]
    - [6.035, 6.845]
    - [6.07, 6.797]
    - [6.893, 6.53]
  - type: ellipse
    center: [8.25, 7.59]
    radii: [0.593, 0.253]
    angle: -0.41
  - type: circle
    center: [2.562, 1.933]
    radius: 0.596
  - type: polygon
    vertices:
    - [5.902, 6.562]
    - [5.574, 6.615]
    - [5.506, 6.511]
    - [5.021, 5.083]
    - [5.525, 5.028]
    - [5.935, 4.87]
  - type: polygon
    vertices:
    - [2.222, 6.708]
    - [2.18, 6.863]
    - [1.796, 7.313]
    - [1.372, 7.184]
    - [1.442, 6.075]
    - [1.613, 6.214]
    - [1.755, 6.024]
- name: train-36
  start: {x: 0.0, y: 0.0}
  goal: {x: 1.023, y: 6.228}
  obstacles:
  - type: circle
    center: [7.135, 8.647]
    radius: 0.741
  - type: polygon
    vertices:
    - [4.059, 4.308]
    - [3.709, 3.436]
    - [3.872, 3.441]
    - [3.961, 3.479]
    - [4.334, 3.646]
  - type: circle
    center: [2.756, 2.796]
    radius: 0.947
  - type: ellipse
    center: [7.633, 7.007]
    radii: [0.388, 0.52]
    angle: 1.433
  - type: ellipse
    center: [8.082, 6.507]
    radii: [0.641, 0.749]
    angle: -1.31
  - type: ellipse
    center: [6.902, 5.521]
    radii: [0.785, 0.439]
    angle: 1.418
- name: train-37
  start: {x: 0.0, y: 0.0}
  goal: {x: 2.393, y: 7.875}
  obstacles:
  - type: polygon
    vertices:
    - [8.615, 8.781]
    - [7.372, 9.287]
    - [7.181, 9.517]
    - [6.909, 9.207]
    - [7.055, 9.03]
    - [6.765, 9.033]
    - [8.355, 7.655]
  - type: circle
    center: [1.026, 5.981]
    radius: 0.868
  - type: circle
    center: [4.384, 4.186]
    radius: 0.317
  - type: polygon
    vertices:
    - [6.315, 8.16]
    - [5.86, 7.709]
    - [6.173, 7.186]
    - [6.405, 7.085]
    - [6.771, 7.363]
  - type: circle
    center: [5.953, 8.699]
    radius: 0.973
  - type: polygon
    vertices:
    - [1.934, 2.937]
    - [1.014, 3.109]
    - [0.6, 2.653]
    - [0.545, 1.774]
- name: train-38
  start: {x: 0.0, y: 0.0}
  goal: {x: 6.713, y: 2.302}
  obstacles:
  - type: circle
    center: [2.6, 8.025]
    radius: 0.366
  - type: circle
    center: [3.238, 7.501]
    radius: 0.305
  - type: polygon
    vertices:
    - [9.074, 2.524]
    - [8.965, 2.606]
    - [8.656, 2.444]
    - [8.702, 2.396]
    - [9.207, 2.122]
  - type: ellipse
    center: [7.793, 3.933]
    radii: [1.071, 0.66]
    angle: 0.658
  - type: polygon
    vertices:
    - [3.396, 3.439]
    - [1.644, 3.336]
    - [2.064, 2.639]
  - type: polygon
    vertices:
    - [6.35, 4.643]
    - [5.698, 4.842]
    - [5.863, 3.568]
    - [6.546, 3.593]
    - [6.727, 4.018]
- name: train-39
  start: {x: 0.0, y: 0.0}
  goal: {x: 9.476, y: 1.651}
  obstacles:
  - type: circle
    center: [5.477, 3.405]
    radius: 0.322
  - type: polygon
    vertices:
    - [7.07, 4.586]
    - [6.504, 4.381]
    - [6.446, 3.214]
    - [7.312, 2.945]
  - type: polygon
    vertices:
    - [9.233, 4.785]
    - [9.067, 4.811]
    - [8.423, 5.01]
    - [8.235, 5.046]
    - [9.046, 4.236]
  - type: polygon
    vertices:
    - [2.482, 7.578]
    - [2.922, 7.117]
    - [3.308, 7.603]
  - type: ellipse
    center: [4.904, 5.603]
    radii: [1.149, 0.623]
    angle: 0.027
  - type: ellipse
    center: [7.141, 5.095]
    radii: [0.345, 0.399]
    angle: -0.662
- name: train-40
  start: {x: 0.0, y: 0.0}
  goal: {x: 9.387, y: 4.6}
  obstacles:
  - type: ellipse
    center: [6.881, 2.855]
    radii: [1.141, 0.61]
    angle: -1.225
  - type: ellipse
    center: [4.766, 6.764]
    radii: [0.405, 0.39]
    angle: 1.09
  - type: circle
    center: [6.831, 6.113]
    radius: 0.524
  - type: ellipse
    center: [3.557, 7.327]
    radii: [0.679, 0.439]
    angle: 1.39
  - type: polygon
    vertices:
    - [6.99, 9.149]
    - [6.687, 9.021]
    - [6.671, 8.924]
    - [6.903, 8.482]
    - [7.184, 8.71]
  - type: polygon
    vertices:
    - [7.411, 5.498]
    - [6.594, 5.944]
    - [6.42, 5.83]
    - [6.421, 5.605]
    - [6.288, 5.384]
    - [6.367, 4.747]
    - [6.558, 4.732]
  - type: polygon
    vertices:
    - [4.204, 7.166]
    - [3.652, 5.926]
    - [4.351, 5.977]
  - type: circle
    center: [6.342, 7.158]
    radius: 0.587
- name: train-41
  start: {x: 0.0, y: 0.0}
  goal: {x: 8.532, y: 7.509}
  obstacles:
  - type: polygon
    vertices:
    - [3.537, 7.447]
    - [3.14, 7.287]
    - [2.912, 6.809]
    - [3.101, 6.04]
    - [4.123, 6.07]
    - [4.174, 6.21]
    - [4.284, 6.64]
  - type: circle
    center: [7.286, 1.287]
    radius: 0.771
  - type: polygon
    vertices:
    - [6.992, 5.449]
    - [6.895, 5.823]
    - [6.666, 5.921]
    - [6.169, 5.418]
    - [6.228, 5.402]
    - [6.48, 4.886]
    - [6.533, 4.949]
  - type: ellipse
    center: [8.3, 3.601]
    radii: [0.65, 0.688]
    angle: -1.101
  - type: circle
    center: [7.507, 5.689]
    radius: 0.489
  - type: circle
    center: [4.458, 2.066]
    radius: 0.697
  - type: circle
    center: [6.969, 3.087]
    radius: 0.661
  - type: circle
    center: [3.943, 7.333]
    radius: 0.528
- name: train-42
  start: {x: 0.0, y: 0.0}
  goal: {x: 9.251, y: 9.902}
  obstacles:
  - type: polygon
    vertices:
    - [8.562, 2.057]
    - [8.035, 2.755]
    - [7.935, 2.756]
    - [7.471, 2.744]
    - [7.176, 2.335]
    - [6.895, 1.969]
  - type: circle
    center: [5.921, 1.79]
    radius: 0.311
  - type: circle
    center: [1.668, 1.664]
    radius: 0.916
  - type: ellipse
    center: [8.6, 2.061]
    radii: [0.355, 0.664]
    angle: -0.732
  - type: circle
    center: [5.812, 7.549]
    radius: 0.405
  - type: ellipse
    center: [5.881, 4.192]
    radii: [0.466, 0.612]
    angle: -0.789
  - type: circle
    center: [7.946, 5.306]
    radius: 0.638
  - type: circle
    center: [6.677, 6.229]
    radius: 0.861
- name: train-43
  start: {x: 0.0, y: 0.0}
  goal: {x: 8.441, y: 7.381}
  obstacles:
  - type: circle
    center: [3.649, 4.618]
    radius: 0.693
  - type: circle
    center: [3.36, 7.256]
    radius: 0.332
  - type: polygon
    vertices:
    - [2.856, 8.859]
    - [2.53, 8.972]
    - [2.334, 9.04]
    - [2.161, 8.736]
    - [2.099, 8.537]
  - type: ellipse
    center: [4.848, 4.382]
    radii: [0.52, 0.236]
    angle: -0.975
  - type: polygon
    vertices:
    - [1.283, 5.128]
    - [0.603, 4.579]
    - [1.972, 3.886]
  - type: circle
    center: [6.032, 7.795]
    radius: 0.592
  - type: ellipse
    center: [8.779, 1.821]
    radii: [1.115, 0.674]
    angle: 0.993
  - type: circle
    center: [6.373, 6.291]
    radius: 0.882
- name: train-44
  start: {x: 0.0, y: 0.0}
  goal: {x: 7.688, y: 0.654}
  obstacles:
  - type: circle
    center: [6.742, 3.314]
    radius: 0.662
  - type: circle
    center: [1.613, 6.082]
    radius: 0.465
  - type: polygon
    vertices:
    - [4.56, 1.488]
    - [4.116, 1.741]
    - [4.129, 2.05]
    - [3.358, 0.857]
    - [3.997, 0.121]
    - [4.572, 0.656]
  - type: polygon
    vertices:
    - [4.421, 6.878]
    - [3.252, 6.079]
    - [4.38, 5.53]
  - type: ellipse
    center: [3.548, 4.182]
    radii: [0.629, 0.678]
    angle: -0.835
  - type: ellipse
    center: [4.847, 5.577]
    radii: [0.613, 0.758]
    angle: -0.872
  - type: ellipse
    center: [8.272, 5.848]
    radii: [0.681, 0.755]
    angle: -0.077
  - type: circle
    center: [2.552, 6.089]
    radius: 0.96
- name: train-45
  start: {x: 0.0, y: 0.0}
  goal: {x: 9.793, y: 1.828}
  obstacles:
  - type: ellipse
    center: [5.231, 7.611]
    radii: [0.33, 0.675]
    angle: 0.445
  - type: ellipse
    center: [4.529, 1.784]
    radii: [0.604, 0.353]
    angle: -1.292
  - type: polygon
    vertices:
    - [6.485, 3.195]
    - [5.45, 2.226]
    - [5.958, 1.62]
  - type: polygon
    vertices:
    - [2.822, 5.291]
    - [1.536, 3.629]
    - [2.28, 3.929]
    - [2.48, 3.959]
    - [3.092, 4.256]
  - type: polygon
    vertices:
    - [2.347, 6.989]
    - [1.732, 6.468]
    - [3.055, 5.588]
    - [3.116, 5.604]
  - type: polygon
    vertices:
    - [5.298, 2.781]
    - [4.695, 3.114]
    - [4.206, 2.513]
    - [4.433, 2.419]
    - [4.55, 2.206]
    - [5.247, 2.151]
  - type: circle
    center: [1.773, 4.939]
    radius: 0.505
  - type: circle
    center: [1.138, 5.521]
    radius: 0.624
- name: train-46
  start: {x: 0.0, y: 0.0}
  goal: {x: 0.198, y: 6.562}
  obstacles:
  - type: polygon
    vertices:
    - [6.573, 3.479]
    - [6.746, 3.031]
    - [7.052, 2.747]
    - [7.883, 3.09]
  - type: polygon
    vertices:
    - [2.164, 8.98]
    - [1.551, 9.644]
    - [1.428, 9.739]
    - [0.62, 9.028]
    - [1.202, 8.058]
    - [1.627, 7.973]
    - [2.326, 8.661]
  - type: ellipse
    center: [2.224, 6.253]
    radii: [0.373, 0.499]
    angle: 0.491
  - type: ellipse
    center: [4.655, 5.365]
    radii: [0.538, 0.768]
    angle: -0.723
  - type: polygon
    vertices:
    - [6.701, 5.536]
    - [5.635, 5.497]
    - [5.454, 5.357]
    - [5.952, 4.751]
    - [6.024, 4.78]
    - [6.23, 4.757]
    - [6.336, 4.683]
  - type: polygon
    vertices:
    - [3.798, 2.644]
    - [3.637, 2.672]
    - [2.577, 2.021]
    - [2.73, 1.837]
    - [2.735, 1.829]
    - [3.054, 1.654]
    - [3.754, 1.704]
  - type: circle
    center: [4.78, 4.611]
    radius: 0.324
  - type: polygon
    vertices:
    - [6.086, 4.775]
    - [4.525, 4.52]
    - [5.811, 3.541]
- name: train-47
  start: {x: 0.0, y: 0.0}
  goal: {x: 8.956, y: 4.282}
  obstacles:
  - type: ellipse
    center: [3.865, 5.695]
    radii: [0.37, 0.211]
    angle: 0.493
  - type: ellipse
    center: [3.385, 2.577]
    radii: [0.301, 0.355]
    angle: -0.649
  - type: ellipse
    center: [1.869, 1.551]
    radii: [0.451, 0.451]
    angle: -1.328
  - type: polygon
    vertices:
    - [4.274, 7.479]
    - [3.575, 7.779]
    - [3.178, 7.074]
    - [3.924, 5.975]
  - type: circle
    center: [6.432, 7.823]
    radius: 0.987
  - type: circle
    center: [4.777, 6.528]
    radius: 0.656
  - type: circle
    center: [7.848, 7.272]
    radius: 0.396
  - type: polygon
    vertices:
    - [2.014, 7.966]
    - [1.822, 8.249]
    - [1.482, 8.213]
    - [1.388, 8.478]
    - [1.081, 8.281]
    - [0.92, 7.412]
    - [1.895, 7.693]
- name: train-48
  start: {x: 0.0, y: 0.0}
  goal: {x: 9.488, y: 7.751}
  obstacles:
  - type: circle
    center: [1.615, 8.072]
    radius: 0.571
  - type: circle
    center: [3.147, 7.768]
    radius: 0.76
  - type: polygon
    vertices:
    - [9.632, 4.288]
    - [9.368, 4.434]
    - [8.282, 4.015]
    - [9.096, 2.711]
    - [9.187, 2.554]
    - [9.888, 3.134]
  - type: circle
    center: [3.473, 1.108]
    radius: 0.589
  - type: circle
    center: [2.615, 1.146]
    radius: 0.666
  - type: circle
    center: [8.463, 8.524]
    radius: 0.379
  - type: polygon
    vertices:
    - [5.399, 8.655]
    - [5.186, 8.398]
    - [5.162, 8.126]
    - [5.904, 8.165]
  - type: ellipse
    center: [4.815, 4.692]
    radii: [0.952, 0.748]
    angle: -1.208
- name: train-49
  start: {x: 0.0, y: 0.0}
  goal: {x: 9.242, y: 4.67}
  obstacles:
  - type: polygon
    vertices:
    - [6.691, 7.89]
    - [5.857, 7.289]
    - [6.583, 6.994]
  - type: polygon
    vertices:
    - [5.211, 8.879]
    - [4.443, 9.539]
    - [3.93, 9.692]
    - [4.21, 7.965]
    - [4.511, 8.024]
    - [4.802, 7.779]
  - type: circle
    center: [4.077, 1.078]
    radius: 0.466
  - type: polygon
    vertices:
    - [9.321, 2.998]
    - [8.246, 3.802]
    - [7.835, 2.476]
  - type: circle
    center: [8.889, 3.077]
    radius: 0.65
  - type: circle
    center: [7.164, 8.842]
    radius: 0.657
  - type: circle
    center: [6.066, 1.588]
    radius: 0.849
  - type: polygon
    vertices:
    - [8.914, 3.117]
    - [8.007, 3.087]
    - [8.142, 2.346]
