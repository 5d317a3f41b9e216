# Byte order mark, and non-ASCII text (café, €, 漢字) before the materials:
# material values are cut from the text by byte offset, which must count
# characters the way libyaml does.
camera: {fov_deg: 40}  # ééé
materials:
  "été":
    ior: 1.25
    refract: 1
  röd: {kd: [0.5, 0.25, 0.125]}
objects:
  - {sphere: {center: [0, 0, 5], radius: 1}, material: "été"}
  - {sphere: {center: [2, 0, 5], radius: 1}, material: röd}
