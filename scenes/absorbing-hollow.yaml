# Absorbing hollow sphere (course notes, part III, "Your work": fill an absorbing
# substance into the hollow sphere).
#
# A glass shell (ior 1.5, exact Fresnel, a faint green tint: Beer absorption
# (0.3, 0.05, 0.25) per unit) whose cavity is filled, through `fill:`, with an
# amber liquid of its own index (ior 1.333, absorption (0.15, 0.8, 1.6) per unit).
#
# What to look for:
#  - the liquid is darkest and most saturated through the middle, where the chord
#    through it is longest (2 x 1.12 = 2.24 units: exp(-c x) = (0.71, 0.17, 0.03)),
#    and turns pale towards the rim of the cavity where the chord shortens;
#  - the glass wall is a thin bright ring: it is only 0.08 thick and hardly absorbs;
#  - the checkered floor seen through the sphere is upside down: the liquid ball is
#    a lens (glass/liquid interfaces use n_glass/n_liquid, not n_glass/1);
#  - the rim reflects the sky and floor strongly (exact Fresnel towards grazing).
# The adaptive threshold (POV-Ray's default adc_bailout, ~1/255) drops the many weak
# internal reflections that exact Fresnel spawns at every interface.
# The camera is at the height of the sphere's centre, so the central ray is
# horizontal, crosses four interfaces at normal incidence and sees the background:
# tests/effects checks that pixel against exp(-c x) and the Fresnel transmittances.
image:  {width: 640, height: 480}
render: {max_depth: 8, threshold: 0.004}
camera: {position: [0, 1.25, -6], look_at: [0, 1.25, 0], up: [0, 1, 0], fov_deg: 45}
background: [0.9, 0.92, 1.0]
lights:
  - {position: [-5, 8, -6], color: [1, 1, 1]}
materials:
  floor:
    checker: {a: [0.9, 0.9, 0.9], b: [0.15, 0.15, 0.15], size: 0.5}
    ka: [0.1, 0.1, 0.1]
    kd: [0.7, 0.7, 0.7]
  glass:  {refract: 1, ior: 1.5, fresnel: exact, absorption: [0.3, 0.05, 0.25]}
  liquid: {ior: 1.333, absorption: [0.15, 0.8, 1.6]}
objects:
  - {plane: {normal: [0, 1, 0], offset: 0}, material: floor}
  - {hollow_sphere: {center: [0, 1.25, 0], radius: 1.2, thickness: 0.08}, material: glass, fill: liquid}
