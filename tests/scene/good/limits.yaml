# Every magnitude limit of the loader, at the limit: this file must load with
# these exact values (tests/scene/test_scene_load.c, test_values_at_the_limits).
camera: {position: [1e15, -1e15, 1e15], look_at: [-1e15, 1e15, -1e15], up: [0, 1, 0], fov_deg: 60}
background: [1e30, 0, 1e30]
ambient_ior: 1e-6
lights:
  - {position: [-1e15, 1e15, 0], color: [1e30, 1e30, 1e30]}
materials:
  bright: {ka: [1e30, 0, 0], kd: [0, 1e30, 0], ks: [0, 0, 1e30], shininess: 1e6}
  dense:  {refract: 1, ior: 1e6, absorption: [1e30, 0, 1e30]}
  thin:   {refract: 1, ior: 1e-6}
  floor:  {checker: {a: [1e30, 1e30, 1e30], b: [0, 0, 0], size: 1e15}}
objects:
  - {sphere: {center: [1e15, 0, -1e15], radius: 1e15}, material: bright}
  - {hollow_sphere: {center: [0, -1e15, 0], radius: 1e15, thickness: 9.99e14}, material: dense, fill: thin}
  - {plane: {normal: [0, 1, 0], offset: -1e15}, material: floor}
