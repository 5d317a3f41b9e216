# Schlick's approximations versus the exact Fresnel equations (course notes,
# part III, "Schlick Approximation"), on the same glass (ior 1.5, c_refract 1):
#   left:   fresnel: exact     (Rs + Rp) / 2
#   middle: fresnel: schlick   R0 + (1 - R0)(1 - cos_i)^5, with cos_i on both sides
#   right:  fresnel: schlick2  cos_t when leaving into the lower index, 1 under TIR
#
# What to look for: seen from outside (entering, n 1 -> 1.5) the three agree to
# within 0.036, so the outer rims look alike. The difference is inside, where rays
# leave the glass (1.5 -> 1): near the critical angle (41.8 deg) the exact R climbs
# to 1, schlick2 follows it, but plain schlick stays near R0 and lets light out
# that should have been reflected. The middle sphere therefore shows a weaker
# bright internal ring and a brighter, less contrasted inner image of the floor
# than its neighbours; left and right are nearly indistinguishable.
image:  {width: 640, height: 480}
render: {max_depth: 8, threshold: 0}
camera: {position: [0, 1.6, -7.5], look_at: [0, 1.0, 0], up: [0, 1, 0], fov_deg: 55}
background: [0.3, 0.45, 0.75]
lights:
  - {position: [-6, 10, -8], color: [1, 1, 1]}
materials:
  floor:
    checker: {a: [0.95, 0.85, 0.6], b: [0.15, 0.1, 0.1], size: 0.5}
    ka: [0.1, 0.1, 0.1]
    kd: [0.75, 0.75, 0.75]
  exact:    {refract: 1, ior: 1.5, fresnel: exact}
  schlick:  {refract: 1, ior: 1.5, fresnel: schlick}
  schlick2: {refract: 1, ior: 1.5, fresnel: schlick2}
objects:
  - {plane: {normal: [0, 1, 0], offset: 0}, material: floor}
  - {sphere: {center: [-2.3, 1.0, 0], radius: 1}, material: exact}
  - {sphere: {center: [0, 1.0, 0], radius: 1}, material: schlick}
  - {sphere: {center: [2.3, 1.0, 0], radius: 1}, material: schlick2}
