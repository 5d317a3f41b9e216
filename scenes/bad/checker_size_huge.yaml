camera: {position: [0, 1, -5], look_at: [0, 1, 0]}
materials:
  floor: {checker: {a: [1, 1, 1], b: [0, 0, 0], size: 1e16}}
objects:
  - {plane: {normal: [0, 1, 0]}, material: floor}
