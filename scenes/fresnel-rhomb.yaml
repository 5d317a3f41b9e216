# A Fresnel rhomb (n = 1.51) turning linear light circular: two total internal
# reflections at theta = 54.6231 deg (the root of tan(d/2) = cos(theta)
# sqrt(sin^2(theta) - 1/n^2) / sin^2(theta) for d = 45 deg; the other root is
# 48.6244 deg) add 90 deg of phase between s and p. The rhomb is a 1-high slab
# cut by the two end faces normal to the inner ray d_in = (sin, cos, 0), which
# enters at mid-height, meets the top and the bottom and leaves normally. The
# light is made linear at +45 deg to the rhomb's plane of incidence by a Brewster
# reflection (arctan 1.5) off an absorbing glass ball, from an emitting ball;
# the camera looks back into the exit face. At the image centre the light is
# circular: stokes.S3 = -S0 (|S3|/S0 = 1; validation/check_polarization.c
# checks it to 1e-10 with its own copy of this layout). max_depth 5 is exactly
# that path (exit face, bottom, top, entry face, mirror, emitter), which cuts
# the 4 % reflections at the end faces that would bring light of other phases.
image:  {width: 161, height: 121}
render: {max_depth: 5, threshold: 0, polarization: stokes}
camera: {position: [6.078123581758, 2.815809649961, 0.000000000000], look_at: [2.816678247991, 0.500000000000, 0.000000000000], up: [0, 0, 1], fov_deg: 50}
background: [0, 0, 0]
materials:
  glass: {refract: 1, ior: 1.51, fresnel: exact, ka: [0, 0, 0], ks: [0, 0, 0]}
  mirror:
    refract: 1
    ior: 1.5
    fresnel: exact
    ka: [0, 0, 0]
    ks: [0, 0, 0]
    absorption: [10000, 10000, 10000]
  sky: {ka: [1, 1, 1], kd: [0, 0, 0]}
objects:
  - intersection:
      - {box: {min: [-20, 0, -1], max: [20, 1, 1]}}
      - {plane: {normal: [0.815361333442, 0.578952412490, 0], offset: 2.586086738403}}
      - {plane: {normal: [-0.815361333442, -0.578952412490, 0], offset: -0.289476206245}}
    material: glass
  - {sphere: {center: [-3.373100696722, -2.616671207141, -0.588348405415], radius: 1}, material: mirror}
  - {sphere: {center: [-11.559335293289, 1.898474910170, 7.832567422374], radius: 3}, material: sky}
