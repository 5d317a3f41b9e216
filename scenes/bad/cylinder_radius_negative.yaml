camera: {position: [0, 1, -5], look_at: [0, 1, 0]}
materials:
  glass: {refract: 1, ior: 1.5}
objects:
  - {cylinder: {base: [0, 0, 0], apex: [0, 2, 0], radius: -0.5}, material: glass}
