# A pile of plates polarizer: four glass plates (n = 1.5, 1 thick, 1 apart) seen
# from below, looking up through them at a lit sky (ka only, no lights) at
# Brewster's angle arctan(1.5) = 56.31 deg at the image centre. Each plate
# passes all the p light there and reflects a share of the s light, so the
# transmitted light grows more p-polarized with every plate: S1/S0 (s = the
# image's horizontal) = (T_s - T_p) / (T_s + T_p) with Stokes' sum per
# polarization, T = (1 - R) / (1 + (2m - 1) R), validated by
# validation/check_polarization.c (its own scene, rays at 40 and 56.31 deg).
# The analyzer at 0 deg (horizontal, s) shows what remains of the s light.
image:  {width: 161, height: 121}
render: {max_depth: 8, threshold: 0.01, polarization: stokes}
camera:
  position: [0, -1, 0]
  look_at: [1.5, 0, 0]
  up: [0, 0, 1]
  fov_deg: 60
  polarizer: {angle_deg: 0}
background: [0, 0, 0]
materials:
  glass: {refract: 1, ior: 1.5, fresnel: exact, ka: [0, 0, 0], ks: [0, 0, 0]}
  sky:
    checker: {a: [1, 1, 1], b: [0.6, 0.7, 0.9], size: 2}
    ka: [1, 1, 1]
    kd: [0, 0, 0]
objects:
  - {box: {min: [-1000, 0, -1000], max: [1000, 1, 1000]}, material: glass}
  - {box: {min: [-1000, 2, -1000], max: [1000, 3, 1000]}, material: glass}
  - {box: {min: [-1000, 4, -1000], max: [1000, 5, 1000]}, material: glass}
  - {box: {min: [-1000, 6, -1000], max: [1000, 7, 1000]}, material: glass}
  - {box: {min: [-1000, 8, -1000], max: [1000, 9, 1000]}, material: sky}
