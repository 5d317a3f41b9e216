# Every section and every material field, with values the unit test checks.
image:   {width: 800, height: 600}
render:  {max_depth: 7, threshold: 0.01, spp: 4, shadows: opaque, offset: fixed, offset_eps: 1e-5}
camera:  {position: [0, 2, -8], look_at: [0, 1, 0], up: [0, 1, 0], fov_deg: 55}
background: [0.2, 0.3, 0.5]
ambient_ior: 1.0003
lights:
  - {position: [-5, 10, -10], color: [1, 0.9, 0.8]}
  - position: [5, 10, -10]
materials:
  floor:  {checker: {a: [0.9, 0.9, 0.9], b: [0.1, 0.1, 0.1], size: 2}, kd: [0.9, 0.9, 0.9], ka: [0.1, 0.1, 0.1]}
  mirror: {reflect: 1}
  glass:
    refract: 0.9
    reflect: 0.1
    ior: 1.5
    ks: [1, 1, 1]
    shininess: 50
    fresnel: schlick2
    absorption: [0.1, 0.2, 0.3]
  liquid: {refract: 1, ior: 1.333, fresnel: exact}
objects:
  - {plane: {normal: [0, 2, 0], offset: -1}, material: floor}
  - {sphere: {center: [-3, 1, 0], radius: 1}, material: mirror}
  - hollow_sphere:
      center: [1, 1, 0]
      radius: 1
      thickness: 0.1
    material: glass
    fill: liquid
