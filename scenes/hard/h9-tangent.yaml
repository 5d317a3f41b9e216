# HARD_CASES.md H9: tangent ray, sphere C = 0, r = 1, o = (-5, 1, 0), d = (1, 0, 0); the
# discriminant is exactly 0: a hit at t = 5 with cos_i = 0 (or a consistent miss),
# never NaN. The mirror's reflected ray must leave the sphere.
# One pixel whose camera ray IS the hard case's ray: the 1 x 1 image's only pixel
# centre looks exactly along look_at - position (x0 = y0 = 0), so
# `glint raytree h9-tangent.yaml --pixel 0,0` prints the hit of that ray
# (tests/hardcases/cli_hardcases.sh checks it).
image:  {width: 1, height: 1}
render: {max_depth: 3}
camera: {position: [-5, 1, 0], look_at: [0, 1, 0], up: [0, 1, 0], fov_deg: 30}
background: [0.3, 0.4, 0.6]
lights:
  - {position: [0.25, 10, 5], color: [1, 1, 1]}
materials:
  mirror: {reflect: 1}
objects:
  - {sphere: {center: [0, 0, 0], radius: 1}, material: mirror}
