# A straight optical fibre lit from one end: a glass core (n = 1.62, radius
# 0.2) inside a cladding (n = 1.40, radius 0.3), NA = sqrt(1.62^2 - 1.40^2) =
# 0.82, so light entering the end face within asin(0.82) = 55 deg of the
# axis is guided by total internal reflection. A bright lamp (a white ball
# lit only by its ambient term, large enough to fill the cone of guided rays
# leaving the far end) stands beyond the far end. Seen from near the
# axis, the near end face glows: the rays the camera sends into it within the
# acceptance cone are guided down the fibre to the lamp, while the fibre's
# side stays dark. The core's end faces sit 0.01 inside the cladding's (faces
# in one plane would be one surface of two media). The leaking rays' Fresnel
# trees double at every wall, so the render cuts branches below 1e-3.
# validation_fibre checks the acceptance angle and the reflection count.
image:  {width: 640, height: 480}
render: {max_depth: 40, threshold: 1e-3}
camera: {position: [-6.5, 1.2, -2.2], look_at: [-4, 0, 0], up: [0, 1, 0], fov_deg: 40}
background: [0.02, 0.02, 0.04]
lights:
  - {position: [-6, 8, -6], color: [0.6, 0.6, 0.6]}
materials:
  floor:
    checker: {a: [0.5, 0.5, 0.5], b: [0.1, 0.1, 0.1], size: 0.5}
    ka: [0.05, 0.05, 0.05]
    kd: [0.6, 0.6, 0.6]
  lamp: {ka: [1, 0.95, 0.8], kd: [0, 0, 0]}
  cladding: {refract: 1, ior: 1.40, fresnel: exact}
  core: {refract: 1, ior: 1.62, fresnel: exact}
objects:
  - {plane: {normal: [0, 1, 0], offset: -1.3}, material: floor}
  - {sphere: {center: [5.4, 0, 0], radius: 1.2}, material: lamp}
  - {cylinder: {base: [-4, 0, 0], apex: [4, 0, 0], radius: 0.3}, material: cladding}
  - {cylinder: {base: [-3.99, 0, 0], apex: [3.99, 0, 0], radius: 0.2}, material: core}
