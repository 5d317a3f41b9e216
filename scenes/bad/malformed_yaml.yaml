camera: {position: [0, 1, -5], look_at: [0, 1, 0]}
objects:
  - {sphere: {center: [0, 1, 0], radius: 1}, material: red
  - {plane: {normal: [0, 1, 0]}, material: red}
