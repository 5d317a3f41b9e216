camera: {position: [0, 1, -5], look_at: [0, 1, 0]}
materials:
  glass: {refract: 1, ior: 1.5}
objects:
  - {cylinder: {base: [1, 2, 3], apex: [1, 2, 3], radius: 1}, material: glass}
