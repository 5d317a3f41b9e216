# HARD_CASES.md H10: small far sphere, C = (0, 0, 1e8), r = 1, o = (0, 0.5, 0),
# d = (0, 0, 1): t = (99999999.133974596216, 100000000.86602540378).
# One pixel whose camera ray IS the hard case's ray: the 1 x 1 image's only pixel
# centre looks exactly along look_at - position (x0 = y0 = 0), so
# `glint raytree h10-small-far.yaml --pixel 0,0` prints the hit of that ray
# (tests/hardcases/cli_hardcases.sh checks it).
image:  {width: 1, height: 1}
render: {max_depth: 1}
camera: {position: [0, 0.5, 0], look_at: [0, 0.5, 1], up: [0, 1, 0], fov_deg: 30}
background: [0.3, 0.4, 0.6]
lights:
  - {position: [0.25, 10, 5], color: [1, 1, 1]}
materials:
  white: {kd: [0.8, 0.8, 0.8]}
objects:
  - {sphere: {center: [0, 0, 100000000], radius: 1}, material: white}
