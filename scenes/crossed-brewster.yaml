# Two reflections off glass (n = 2.4) at Brewster's angle arctan(2.4) = 67.38 deg,
# with planes of incidence 90 deg apart: what averaging Rs and Rp hides. The
# camera sees ball 2, which reflects ball 1, which reflects the sky. At the image
# centre both reflections are at Brewster's angle: the first leaves only s light,
# which the second, its plane turned by 90 deg, meets as p and does not reflect
# (Rp = 0): the Stokes render is dark there, while averaging says R1 R2 / 4 =
# 0.248^2 of the sky (6 %). The balls swallow what they refract (absorption),
# ks = 0 and no lights: every pixel is reflections of the sky and the floor.
# Geometry (made by hand from the Brewster direction): ball 1 touches the origin
# (radius 3) with normal +y; the ray reaching it comes from ball 2 (radius 6),
# 8 units back along
# d1 = (sin, -cos, 0) of the angle; ball 2's normal there is cos d1 + sin w, w
# perpendicular to both d1 and ball 1's plane of incidence; the camera is 9 back
# along the direction that reflects into d1. The cost study's `polarization`
# knob measures the difference (docs/cost.md).
image:  {width: 320, height: 240}
render: {max_depth: 4, threshold: 0, polarization: stokes}
camera: {position: [-13.234410560, 5.514337733, 6.390532544], look_at: [-7.384615385, 3.076923077, 0.000000000], up: [0, 1, 0], fov_deg: 40}
background: [1, 1, 1]
materials:
  glass:
    refract: 1
    ior: 2.4
    fresnel: exact
    ka: [0, 0, 0]
    ks: [0, 0, 0]
    absorption: [1000, 1000, 1000]
  floor:
    checker: {a: [0.8, 0.8, 0.8], b: [0.2, 0.2, 0.2], size: 1}
    ka: [1, 1, 1]
    kd: [0, 0, 0]
objects:
  - {sphere: {center: [0.000000000, -3.000000000, 0.000000000], radius: 3}, material: glass}
  - {sphere: {center: [-9.514792899, 3.964497041, -5.538461538], radius: 6}, material: glass}
  - {plane: {normal: [0, 1, 0], offset: -12}, material: floor}
