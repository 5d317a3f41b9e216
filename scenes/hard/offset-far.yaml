# Self-intersection test scene, unit size, translated by (1e6, 1e6, 1e6).
# The same scene at every scale and position (tests/hardcases/test_offset_scenes.c):
# a diffuse floor, a diffuse sphere resting on it (contact shadow), a mirror, a
# solid glass sphere and a thin glass shell; no falloff and no absorption, so the
# image is the same at every scale. render.offset: scaled (the default); the test
# also renders it with the fixed bias, render: {offset: fixed, offset_eps: 1e-4}.
image:  {width: 96, height: 72}
render: {max_depth: 4}
camera: {position: [1000000, 1000001.6, 999994], look_at: [1000000, 1000000.8, 1000000], up: [0, 1, 0], fov_deg: 50}
background: [0.3, 0.4, 0.6]
lights:
  - {position: [999996, 1000006, 999995], color: [1, 1, 1]}
  - {position: [1000006, 1000001.2, 999999], color: [0.4, 0.4, 0.4]}
materials:
  floor:  {ka: [0.1, 0.1, 0.1], kd: [0.8, 0.8, 0.8]}
  red:    {ka: [0.1, 0.02, 0.02], kd: [0.8, 0.2, 0.2], ks: [0.5, 0.5, 0.5], shininess: 30}
  mirror: {reflect: 0.8, kd: [0.2, 0.2, 0.2]}
  glass:  {refract: 0.9, ior: 1.5, fresnel: exact, ks: [0.5, 0.5, 0.5], shininess: 60}
objects:
  - {plane: {normal: [0, 1, 0], offset: 1000000}, material: floor}
  - {sphere: {center: [999997.8, 1000001, 1000001], radius: 1}, material: red}
  - {sphere: {center: [1000000, 1000001.1, 1000002.2], radius: 1.1}, material: mirror}
  - {sphere: {center: [1000002.1, 1000000.75, 1000000.2], radius: 0.7}, material: glass}
  - {hollow_sphere: {center: [1000000.5, 1000000.45, 999998.3], radius: 0.45, thickness: 0.02}, material: glass}
