# 10000 spheres from one seeded sphere_field (docs/scene-format.md gives the
# generator's algorithm), over a checker floor: the load and media-check
# benchmark, and the scene the bounding hierarchy is measured on.
image:  {width: 640, height: 480}
render: {max_depth: 4}
camera: {position: [0, 6, -20], look_at: [0, 4, 15], up: [0, 1, 0], fov_deg: 60}
background: [0.2, 0.3, 0.5]
lights:
  - {position: [-20, 40, -30], color: [1, 1, 1]}
materials:
  floor: {checker: {a: [0.9, 0.9, 0.9], b: [0.1, 0.1, 0.1], size: 2}, kd: [0.9, 0.9, 0.9]}
  paint: {kd: [0.8, 0.3, 0.2], ks: [0.3, 0.3, 0.3], shininess: 30, reflect: 0.2}
objects:
  - {plane: {normal: [0, 1, 0], offset: 0}, material: floor}
  - {sphere_field: {count: 10000, seed: 7, min: [-10, 0.5, 5], max: [10, 10.5, 25], radius: [0.05, 0.15]}, material: paint}
