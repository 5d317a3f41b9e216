# The white furnace: only dielectric objects (exact Fresnel, no absorption, no
# lights, no local shading) under a uniform background of 0.5. With no loss
# anywhere every pixel must come out 0.5 as the depth grows; what it misses is
# exactly the weight the depth limit and the adaptive threshold cut
# (`glint render --stats` prints it as "Dropped weight"). Glass, water and
# diamond spheres over a glass slab. validation_furnace checks the balance
# pixel + dropped x 0.5 = 0.5 on this scene at twelve depth/threshold pairs.
image:  {width: 320, height: 240}
render: {max_depth: 12, threshold: 1e-6}
camera: {position: [0, 1.5, -6], look_at: [0, 0.5, 0], up: [0, 1, 0], fov_deg: 50}
background: [0.5, 0.5, 0.5]
lights: []
materials:
  glass:   {refract: 1, ior: 1.5, fresnel: exact}
  water:   {refract: 1, ior: 1.33, fresnel: exact}
  diamond: {refract: 1, ior: 2.42, fresnel: exact}
objects:
  - {sphere: {center: [-1.6, 0.8, 0], radius: 0.8}, material: glass}
  - {sphere: {center: [0, 0.8, 0.5], radius: 0.7}, material: water}
  - {sphere: {center: [1.6, 0.8, 0], radius: 0.8}, material: diamond}
  - {box: {min: [-2.5, -0.6, -1], max: [2.5, -0.2, 2]}, material: glass}
