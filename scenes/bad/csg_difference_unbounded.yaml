camera: {position: [0, 1, -5], look_at: [0, 1, 0]}
materials:
  glass: {refract: 1, ior: 1.5}
objects:
  - difference:
      - {plane: {normal: [0, 1, 0], offset: 0}}
      - {sphere: {center: [0, 0, 0], radius: 1}}
    material: glass
