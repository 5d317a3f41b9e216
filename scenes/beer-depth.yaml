# Beer's law at several depths (course notes, part III, "Beer's Law":
# I = I0 exp(-c x)): four balls of one absorbing medium (absorption
# (1.2, 0.5, 0.15) per unit: red goes first, blue last), radii 0.3, 0.6, 0.9, 1.2.
#
# The medium is index matched to the air (ior 1, Fresnel none), so rays go straight
# through and the only effect is absorption along the chord x = 2 sqrt(R^2 - b^2) at
# impact parameter b. What to look for: the small ball is a pale cyan, the big one a
# deep blue through its middle; every ball fades to clear at its rim (x -> 0), and the
# floor seen through them is undistorted, only tinted. The balls float at the
# same height, a little above the camera, so their middles are seen against the sky;
# their shadows are tinted too (filtered shadow rays carry Beer absorption). tests/effects traces rays at
# several b through each ball and checks exp(-c 2 sqrt(R^2 - b^2)) to 1e-12.
image:  {width: 640, height: 480}
render: {max_depth: 4, threshold: 0}
camera: {position: [0, 1.0, -8], look_at: [0, 1.0, 0], up: [0, 1, 0], fov_deg: 50}
background: [0.95, 0.95, 0.95]
lights:
  - {position: [-5, 9, -7], color: [1, 1, 1]}
materials:
  floor:
    checker: {a: [0.95, 0.95, 0.95], b: [0.2, 0.2, 0.2], size: 0.5}
    ka: [0.1, 0.1, 0.1]
    kd: [0.75, 0.75, 0.75]
  dye: {refract: 1, ior: 1, absorption: [1.2, 0.5, 0.15]}
objects:
  - {plane: {normal: [0, 1, 0], offset: 0}, material: floor}
  - {sphere: {center: [-3.2, 1.3, 0], radius: 0.3}, material: dye}
  - {sphere: {center: [-1.9, 1.3, 0], radius: 0.6}, material: dye}
  - {sphere: {center: [-0.1, 1.3, 0], radius: 0.9}, material: dye}
  - {sphere: {center: [2.35, 1.3, 0], radius: 1.2}, material: dye}
