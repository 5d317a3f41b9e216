camera: {position: [0, 1, -5], look_at: [0, 1, 0]}
materials:
  glass: {refract: 1, ior: 1.5}
objects:
  - union:
      - union:
          - {sphere: {center: [0, 0, 0], radius: 1}}
          - {sphere: {center: [1, 0, 0], radius: 1}}
          - {sphere: {center: [2, 0, 0], radius: 1}}
      - union:
          - {sphere: {center: [0, 0, 1], radius: 1}}
          - {sphere: {center: [1, 0, 1], radius: 1}}
          - {sphere: {center: [2, 0, 1], radius: 1}}
      - union:
          - {sphere: {center: [0, 0, 2], radius: 1}}
          - {sphere: {center: [1, 0, 2], radius: 1}}
          - {sphere: {center: [2, 0, 2], radius: 1}}
      - union:
          - {sphere: {center: [0, 0, 3], radius: 1}}
          - {sphere: {center: [1, 0, 3], radius: 1}}
          - {sphere: {center: [2, 0, 3], radius: 1}}
      - union:
          - {sphere: {center: [0, 0, 4], radius: 1}}
          - {sphere: {center: [1, 0, 4], radius: 1}}
          - {sphere: {center: [2, 0, 4], radius: 1}}
      - union:
          - {sphere: {center: [0, 0, 5], radius: 1}}
          - {sphere: {center: [1, 0, 5], radius: 1}}
          - {sphere: {center: [2, 0, 5], radius: 1}}
    material: glass
