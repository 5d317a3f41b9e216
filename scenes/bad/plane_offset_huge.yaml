camera: {position: [0, 1, -5], look_at: [0, 1, 0]}
materials:
  red: {kd: [0.8, 0.1, 0.1]}
objects:
  - {plane: {normal: [0, 1, 0], offset: -1e16}, material: red}
