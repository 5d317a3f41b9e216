camera: {position: [0, 1, -5], look_at: [0, 1, 0]}
materials:
  red: {kd: [0.8, 0.1, 0.1]}
objects:
  - {hollow_sphere: {center: [-1.5e15, 1, 0], radius: 1, thickness: 0.1}, material: red}
