# The fault tests' scene (tests/faults/lib.sh tiny_scene sets its size): two
# spheres, glass and mirror, over a checker floor; fast at any small size.
image: {width: WIDTH, height: HEIGHT}
render: {max_depth: 4, threshold: 0}
camera: {position: [0, 1.2, -5], look_at: [0, 0.9, 0], up: [0, 1, 0], fov_deg: 55}
background: [0.3, 0.4, 0.6]
lights: [{position: [-4, 9, -9], color: [1, 1, 1]}]
materials:
  ground: {checker: {a: [0.85, 0.85, 0.85], b: [0.2, 0.2, 0.2], size: 1}, ka: [0.1, 0.1, 0.1], kd: [0.7, 0.7, 0.7]}
  glass: {refract: 1, ior: 1.5}
  mirror: {reflect: 1}
objects:
  - {plane: {normal: [0, 1, 0], offset: 0}, material: ground}
  - {sphere: {center: [-1.2, 1, 0.4], radius: 1}, material: glass}
  - {sphere: {center: [1.2, 1, 0.4], radius: 1}, material: mirror}
