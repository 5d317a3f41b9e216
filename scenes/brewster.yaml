# Brewster's angle: a glass floor (n = 1.5) seen at theta_B = arctan(1.5) =
# 56.31 deg from its normal at the image centre (camera at height 2, 3 back:
# tan(theta) = 3 / 2). The reflected light there is fully s-polarized (its
# S1 / S0 = 1, the field horizontal in the image); with the analyzer at 90 deg
# (vertical, crossed with it) the reflection vanishes at the centre and only
# the p part of nearby angles remains. The glass holds a black floor one unit
# down, so no transmitted light comes back: every pixel is the background's
# reflection. ks = 0: no highlight, which would be unpolarized. Render with
# polarization averaged (delete the two keys) to see what averaging shows.
image:  {width: 161, height: 121}
render: {max_depth: 4, threshold: 0, polarization: stokes}
camera:
  position: [0, 2, -3]
  look_at: [0, 0, 0]
  up: [0, 1, 0]
  fov_deg: 50
  polarizer: {angle_deg: 90}
background: [0.9, 0.9, 0.9]
materials:
  glass: {refract: 1, ior: 1.5, fresnel: exact, ks: [0, 0, 0]}
  black: {ka: [0, 0, 0], kd: [0, 0, 0], ks: [0, 0, 0]}
objects:
  - {plane: {normal: [0, 1, 0], offset: 0}, material: glass}
  - {plane: {normal: [0, 1, 0], offset: -1}, material: black}
