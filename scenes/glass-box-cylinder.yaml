# A glass slab and a glass rod on a checkered ground: the first closed shapes
# with flat faces and a curved side, each placed by a transform.
#   left:  a box 2 x 1.2 x 1.2 turned 25 deg about the vertical axis. Through its
#          front face the checker shifts sideways (a parallel slab displaces a
#          ray without turning it); through its top, seen obliquely, the floor
#          appears raised by the slab's apparent depth, and the side faces show
#          total internal reflection;
#   right: a cylinder of radius 0.6 lying on its side (axis along x, then turned
#          -35 deg about the vertical), which acts as a cylindrical lens: the
#          checker behind it is flipped and squeezed across the axis only.
# Both rest 0.01 deep in the floor, so no glass face lies exactly in the floor's
# plane (coplanar surfaces make either renderer pick one at random).
# Fresnel is exact, so the faces reflect more at grazing angles.
image:  {width: 640, height: 480}
render: {max_depth: 8, threshold: 0}
camera: {position: [0, 2.6, -7], look_at: [0, 0.6, 0], up: [0, 1, 0], fov_deg: 55}
background: [0.25, 0.35, 0.55]
lights:
  - {position: [-6, 10, -9], color: [1, 1, 1]}
materials:
  floor:
    checker: {a: [0.9, 0.9, 0.9], b: [0.15, 0.15, 0.15], size: 1}
    ka: [0.1, 0.1, 0.1]
    kd: [0.7, 0.7, 0.7]
  glass: {refract: 1, ior: 1.5, fresnel: exact}
objects:
  - {plane: {normal: [0, 1, 0], offset: 0}, material: floor}
  - box:
      min: [-1, -0.01, -0.6]
      max: [1, 1.19, 0.6]
      transform: [{rotate: [0, 25, 0]}, {translate: [-1.7, 0, 0.4]}]
    material: glass
  - cylinder:
      base: [-1.1, 0, 0]
      apex: [1.1, 0, 0]
      radius: 0.6
      transform: [{rotate: [0, -35, 0]}, {translate: [1.7, 0.59, 0.4]}]
    material: glass
