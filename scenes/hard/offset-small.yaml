# Self-intersection test scene, scaled by 1e-4 (radii 1e-4 .. 4.5e-5, shell wall 2e-6).
# The same scene at every scale and position (tests/hardcases/test_offset_scenes.c):
# a diffuse floor, a diffuse sphere resting on it (contact shadow), a mirror, a
# solid glass sphere and a thin glass shell; no falloff and no absorption, so the
# image is the same at every scale. render.offset: scaled (the default); the test
# also renders it with the fixed bias, render: {offset: fixed, offset_eps: 1e-4}.
image:  {width: 96, height: 72}
render: {max_depth: 4}
camera: {position: [0, 0.00016, -0.0006000000000000001], look_at: [0, 8e-05, 0], up: [0, 1, 0], fov_deg: 50}
background: [0.3, 0.4, 0.6]
lights:
  - {position: [-0.0004, 0.0006000000000000001, -0.0005], color: [1, 1, 1]}
  - {position: [0.0006000000000000001, 0.00012, -0.0001], color: [0.4, 0.4, 0.4]}
materials:
  floor:  {ka: [0.1, 0.1, 0.1], kd: [0.8, 0.8, 0.8]}
  red:    {ka: [0.1, 0.02, 0.02], kd: [0.8, 0.2, 0.2], ks: [0.5, 0.5, 0.5], shininess: 30}
  mirror: {reflect: 0.8, kd: [0.2, 0.2, 0.2]}
  glass:  {refract: 0.9, ior: 1.5, fresnel: exact, ks: [0.5, 0.5, 0.5], shininess: 60}
objects:
  - {plane: {normal: [0, 1, 0], offset: 0}, material: floor}
  - {sphere: {center: [-0.00022000000000000003, 0.0001, 0.0001], radius: 0.0001}, material: red}
  - {sphere: {center: [0, 0.00011000000000000002, 0.00022000000000000003], radius: 0.00011000000000000002}, material: mirror}
  - {sphere: {center: [0.00021, 7.500000000000001e-05, 2e-05], radius: 7e-05}, material: glass}
  - {hollow_sphere: {center: [5e-05, 4.5e-05, -0.00017], radius: 4.5e-05, thickness: 2.0000000000000003e-06}, material: glass}
