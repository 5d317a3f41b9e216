# Self-intersection test scene, scaled by 1e12 (ulp(1e12) = 1.2e-4, above the fixed bias).
# The same scene at every scale and position (tests/hardcases/test_offset_scenes.c):
# a diffuse floor, a diffuse sphere resting on it (contact shadow), a mirror, a
# solid glass sphere and a thin glass shell; no falloff and no absorption, so the
# image is the same at every scale. render.offset: scaled (the default); the test
# also renders it with the fixed bias, render: {offset: fixed, offset_eps: 1e-4}.
image:  {width: 96, height: 72}
render: {max_depth: 4}
camera: {position: [0, 1600000000000, -6000000000000], look_at: [0, 800000000000, 0], up: [0, 1, 0], fov_deg: 50}
background: [0.3, 0.4, 0.6]
lights:
  - {position: [-4000000000000, 6000000000000, -5000000000000], color: [1, 1, 1]}
  - {position: [6000000000000, 1200000000000, -1000000000000], color: [0.4, 0.4, 0.4]}
materials:
  floor:  {ka: [0.1, 0.1, 0.1], kd: [0.8, 0.8, 0.8]}
  red:    {ka: [0.1, 0.02, 0.02], kd: [0.8, 0.2, 0.2], ks: [0.5, 0.5, 0.5], shininess: 30}
  mirror: {reflect: 0.8, kd: [0.2, 0.2, 0.2]}
  glass:  {refract: 0.9, ior: 1.5, fresnel: exact, ks: [0.5, 0.5, 0.5], shininess: 60}
objects:
  - {plane: {normal: [0, 1, 0], offset: 0}, material: floor}
  - {sphere: {center: [-2200000000000, 1000000000000, 1000000000000], radius: 1000000000000}, material: red}
  - {sphere: {center: [0, 1100000000000, 2200000000000], radius: 1100000000000}, material: mirror}
  - {sphere: {center: [2100000000000, 750000000000, 200000000000], radius: 700000000000}, material: glass}
  - {hollow_sphere: {center: [500000000000, 450000000000, -1700000000000], radius: 450000000000, thickness: 20000000000}, material: glass}
