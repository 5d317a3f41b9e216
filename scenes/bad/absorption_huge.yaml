camera: {position: [0, 1, -5], look_at: [0, 1, 0]}
materials:
  ink: {refract: 1, ior: 1.3, absorption: [1e31, 0, 0]}
objects:
  - {sphere: {center: [0, 1, 0], radius: 1}, material: ink}
