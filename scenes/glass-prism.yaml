# A 60-degree glass prism standing on its base over a checkered floor: the
# intersection of a box (the base and the two ends) with the two half-spaces
# of the faces through the apex, turned 25 deg about the vertical. Through
# its slanted faces the floor behind it is seen deviated towards the apex
# (every ray is bent towards the base), and near the apex the far face
# reflects totally. validation_prism checks this shape's deviation against
# delta = theta_i + asin(n sin(A - theta_1')) - A and the index recovered from
# the minimum deviation. The prism floats 0.05 above the floor, so no face
# lies in the floor's plane. Fresnel is exact.
image:  {width: 640, height: 480}
render: {max_depth: 10, threshold: 0}
camera: {position: [0, 1.6, -7], look_at: [0, 1, 0], up: [0, 1, 0], fov_deg: 40}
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
      - {box: {min: [-3, 0, -1.2], max: [3, 3, 1.2]}}
      - {plane: {normal: [-0.86602540378443865, 0.5, 0], offset: 1.1}}
      - {plane: {normal: [0.86602540378443865, 0.5, 0], offset: 1.1}}
    transform: [{rotate: [0, 25, 0]}, {translate: [0, 0.05, 0]}]
    material: glass
