# Block style throughout, materials listed after their first use, comments
# between entries: must load exactly like the flow-style equivalent in the test.
camera:
  position: [0, 1, -5]
  look_at: [0, 1, 0]
  up: [0, 1, 0]
  fov_deg: 45

objects:
  # the floor
  - plane:
      normal: [3, 4, 0]
    material: floor
  - sphere:
      center: [0, 1, 0]
      radius: 0.5
    material: chrome

materials:
  chrome:
    reflect: 0.8
    ks: [0.5, 0.5, 0.5]
    fresnel: constant
  floor:
    checker:
      a: [1, 1, 1]
      b: [0, 0, 0]
      size: 0.5
