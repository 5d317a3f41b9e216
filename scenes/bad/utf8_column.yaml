camera: {}
# €€€
materials: {"été": {refract: 1, ior: -1}}
objects:
  - {sphere: {center: [0, 1, 0], radius: 1}, material: "été"}
