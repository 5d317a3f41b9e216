camera: {position: [0, 1, -5], look_at: [0, 1, 0]}
materials:
  glass: {refract: 1, ior: 1.5}
objects:
  - intersection:
      - {plane: {normal: [0, 1, 0], offset: 0}}
      - {plane: {normal: [1, 0, 0], offset: 0}}
    material: glass
