camera: {position: [0, 1, -5], look_at: [0, 1, 0]}
materials:
  glass: {reflect: 0.5, refract: 0.6, ior: 1.5}
objects:
  - {sphere: {center: [0, 1, 0], radius: 1}, material: glass}
