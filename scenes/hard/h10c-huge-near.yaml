# HARD_CASES.md H10c: huge near sphere, C = (0, 0, -(1e9 + 1)), r = 1e9, o = (0.25, 0.5, 0),
# d = (0, 0, -1): exact t0 = 1.00000000015625 (double gives 1.0). Partly mirror,
# partly glass: the reflected ray must not re-hit the sphere, the refracted ray must
# reach its far side (t ~ 2e9), the shadow ray must see the light.
# One pixel whose camera ray IS the hard case's ray: the 1 x 1 image's only pixel
# centre looks exactly along look_at - position (x0 = y0 = 0), so
# `glint raytree h10c-huge-near.yaml --pixel 0,0` prints the hit of that ray
# (tests/hardcases/cli_hardcases.sh checks it).
image:  {width: 1, height: 1}
render: {max_depth: 1}
camera: {position: [0.25, 0.5, 0], look_at: [0.25, 0.5, -1], up: [0, 1, 0], fov_deg: 30}
background: [0.3, 0.4, 0.6]
lights:
  - {position: [0.25, 10, 5], color: [1, 1, 1]}
materials:
  glass: {reflect: 0.4, refract: 0.4, ior: 1.5, kd: [0.5, 0.5, 0.5]}
objects:
  - {sphere: {center: [0, 0, -1000000001], radius: 1000000000}, material: glass}
