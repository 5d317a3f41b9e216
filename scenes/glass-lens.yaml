# A biconvex glass lens standing over a checkered floor: the intersection of
# two spheres of radius 2 whose centres are 3.4 apart (a lens 0.6 thick at its
# centre, 2.1 across), turned 20 degrees about y. The floor behind it shows
# through inverted and shrunk, as a converging lens shows a distant scene
# beyond its focal length (f = R / (2 (n - 1)) = 2 for n = 1.5, thin-lens).
# Fresnel is exact; the lens floats 0.15 above the floor.
image:  {width: 640, height: 480}
render: {max_depth: 10, threshold: 0}
camera: {position: [0, 1.6, -6], look_at: [0, 1.1, 0], up: [0, 1, 0], fov_deg: 40}
background: [0.25, 0.35, 0.55]
lights:
  - {position: [-5, 9, -6], color: [1, 1, 1]}
materials:
  floor:
    checker: {a: [0.9, 0.9, 0.9], b: [0.15, 0.15, 0.15], size: 0.5}
    ka: [0.1, 0.1, 0.1]
    kd: [0.7, 0.7, 0.7]
  glass: {refract: 1, ior: 1.5, fresnel: exact}
objects:
  - {plane: {normal: [0, 1, 0], offset: 0}, material: floor}
  - intersection:
      - {sphere: {center: [0, 0, -1.7], radius: 2}}
      - {sphere: {center: [0, 0, 1.7], radius: 2}}
    transform: [{rotate: [0, 20, 0]}, {translate: [0, 1.2, 0]}]
    material: glass
