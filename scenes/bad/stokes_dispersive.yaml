render: {max_depth: 4, polarization: stokes}
camera: {position: [0, 0, -4], look_at: [0, 0, 0]}
materials:
  g: {refract: 1, ior: BK7, fresnel: exact}
objects:
  - {sphere: {center: [0, 0, 0], radius: 1}, material: g}
