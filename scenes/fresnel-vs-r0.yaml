# Fresnel material versus constant reflectance (course notes, part III, "Your work":
# compare a Fresnel material to a transmissive material having an equivalent
# constant reflectance R0).
#
# Two glass spheres with the same index (1.5), the same c_refract = 1, the same
# lighting and surroundings, side by side:
#   left:  fresnel: exact    R(theta) = (Rs + Rp) / 2, rising to 1 at grazing;
#   right: fresnel: constant R = R0 = ((1 - 1.5) / (1 + 1.5))^2 = 0.04 at every angle.
#
# What to look for: through the middle the two spheres look the same (at normal
# incidence R = R0); towards the rim the left sphere turns into a mirror of the
# sky and the floor (R = 0.17 at 70 deg, 0.39 at 80 deg), while the right sphere
# stays transparent to its edge with a faint 4 % reflection everywhere. Inside,
# near the rim, the left sphere also reflects more on the way out (and totally
# past the critical angle of 41.8 deg, which both share).
# The camera is at the height of the centres, so the two central rays are
# horizontal and see the same background: tests/effects checks both.
image:  {width: 640, height: 480}
render: {max_depth: 8, threshold: 0}
camera: {position: [0, 1.05, -6], look_at: [0, 1.05, 0], up: [0, 1, 0], fov_deg: 50}
background: [0.35, 0.55, 0.9]
lights:
  - {position: [-6, 10, -8], color: [1, 1, 1]}
materials:
  floor:
    checker: {a: [0.95, 0.95, 0.95], b: [0.1, 0.1, 0.1], size: 0.5}
    ka: [0.1, 0.1, 0.1]
    kd: [0.75, 0.75, 0.75]
  fresnel:  {refract: 1, ior: 1.5, fresnel: exact}
  constant: {refract: 1, ior: 1.5, fresnel: constant}
objects:
  - {plane: {normal: [0, 1, 0], offset: 0}, material: floor}
  - {sphere: {center: [-1.3, 1.05, 0], radius: 1}, material: fresnel}
  - {sphere: {center: [1.3, 1.05, 0], radius: 1}, material: constant}
