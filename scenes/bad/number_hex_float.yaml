camera: {position: [0, 1, -5], look_at: [0, 1, 0]}
materials:
  red: {kd: [0.8, 0.1, 0.1]}
objects:
  - {sphere: {center: [0, 1, 0], radius: 0x1p0}, material: red}
