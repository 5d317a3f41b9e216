# Snell's window (course notes, part III, "Snell's window"): an underwater viewer
# sees everything above the surface through a cone of light; outside it, the
# underwater world by total internal reflection.
#
# The water is the half-space below the plane y = 0 (refract 1, ior 1.333; the
# side opposite the normal is inside, so the camera at y = -1.5 starts in water).
# The camera looks straight up with a 130 deg horizontal field of view.
#
# What to look for: a bright disc of sky whose angular radius is the critical
# angle of water, asin(1 / 1.333) = 48.6 deg: the whole sky, zenith to horizon, is
# squeezed into it (the ray to the yellow ball hanging above the water leaves the
# surface 24.0 deg off the zenith but reaches the camera only 17.8 deg off the
# axis, at 0.37 of the window's angular radius); outside the disc the surface is a
# perfect mirror showing the tiled pool floor and the coloured balls lying on it
# (upside down), since every ray more than 48.6 deg off the vertical is totally reflected.
# Fresnel is off on purpose, so the window's edge is a sharp jump (with Fresnel it
# would fade continuously into the mirror): tests/effects measures its radius in
# the rendered image along the image's centre lines and compares it with 48.6 deg.
# Nothing but sky is in view along those lines inside the window.
image:  {width: 640, height: 480}
render: {max_depth: 4, threshold: 0}
camera: {position: [0, -1.5, 0], look_at: [0, 0, 0], up: [0, 0, 1], fov_deg: 130}
background: [0.75, 0.88, 1.0]
lights:
  - {position: [4, 12, -3], color: [1, 1, 1]}
materials:
  water: {refract: 1, ior: 1.333}
  tiles:
    checker: {a: [0.85, 0.95, 0.95], b: [0.1, 0.35, 0.55], size: 1}
    ka: [0.15, 0.15, 0.15]
    kd: [0.7, 0.7, 0.7]
  red:    {ka: [0.1, 0.02, 0.02], kd: [0.8, 0.1, 0.1], ks: [0.4, 0.4, 0.4], shininess: 30}
  green:  {ka: [0.02, 0.1, 0.02], kd: [0.1, 0.7, 0.15], ks: [0.4, 0.4, 0.4], shininess: 30}
  orange: {ka: [0.1, 0.05, 0.0], kd: [0.9, 0.45, 0.05], ks: [0.4, 0.4, 0.4], shininess: 30}
  sun:    {ka: [0.6, 0.5, 0.1], kd: [0.5, 0.45, 0.1]}
objects:
  - {plane: {normal: [0, 1, 0], offset: 0}, material: water}
  - {plane: {normal: [0, 1, 0], offset: -4}, material: tiles}
  - {sphere: {center: [5.5, -3.2, 3], radius: 0.8}, material: red}
  - {sphere: {center: [-4, -3.0, 6], radius: 1.0}, material: green}
  - {sphere: {center: [-6, -3.3, -5], radius: 0.7}, material: orange}
  - {sphere: {center: [2, -3.4, -7], radius: 0.6}, material: red}
  - {sphere: {center: [1.6, 4, 1.6], radius: 0.8}, material: sun}
