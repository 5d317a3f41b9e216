# The course notes' recursion-depth figure: the four spheres traced with depth 2.
# Depth 0 shows local shading only (the spheres' (1 - cR - cT) share is 0: black);
# each extra level adds one generation of reflected and refracted rays.
image:  {width: 400, height: 300}
render: {max_depth: 2, threshold: 0}
camera: {position: [0, 2.2, -7], look_at: [0, 0.9, 0], up: [0, 1, 0], fov_deg: 55}
background: [0.25, 0.35, 0.55]
lights:
  - {position: [-6, 10, -9], color: [1, 1, 1]}
materials:
  floor:
    checker: {a: [0.9, 0.9, 0.9], b: [0.15, 0.15, 0.15], size: 1}
    ka: [0.1, 0.1, 0.1]
    kd: [0.7, 0.7, 0.7]
    ks: [0, 0, 0]
  mirror: {reflect: 1}
  glass:  {refract: 1, ior: 1.5}
  half:   {reflect: 0.5, refract: 0.5, ior: 1.5}
objects:
  - {plane: {normal: [0, 1, 0], offset: 0}, material: floor}
  - {sphere: {center: [-3.3, 1, 1], radius: 1}, material: mirror}
  - {sphere: {center: [-1.1, 1, 1], radius: 1}, material: glass}
  - {hollow_sphere: {center: [1.1, 1, 1], radius: 1, thickness: 0.1}, material: glass}
  - {sphere: {center: [3.3, 1, 1], radius: 1}, material: half}
