# The least a scene needs: a camera and one object with a defined material.
# Everything else takes the documented defaults.
camera: {}
materials:
  plain: {}
objects:
  - {sphere: {center: [0, 0, 5], radius: 1}, material: plain}
