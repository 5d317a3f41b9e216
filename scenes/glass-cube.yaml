# A glass cube on a checkered floor, seen from above one edge: the textbook
# image of total internal reflection. Rays entering the top face at a steep
# angle meet a side face beyond the critical angle (41.8 deg for n = 1.5) and
# are reflected inside, so parts of the side faces show the cube's interior and
# the floor seen through the top instead of the floor behind them.
# Fresnel is exact; the cube rests 0.01 deep in the floor (no coplanar faces).
image:  {width: 640, height: 480}
render: {max_depth: 10, threshold: 0}
camera: {position: [3.6, 4.4, -6.4], look_at: [0, 0.8, 0], up: [0, 1, 0], fov_deg: 40}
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
  - box:
      min: [-1, -0.01, -1]
      max: [1, 1.99, 1]
      transform: [{rotate: [0, 30, 0]}]
    material: glass
