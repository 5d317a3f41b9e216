# cmake -DOUT=file.c -DINPUTS="a.glsl|b.glsl" -P embed.cmake: writes each template as
# a NUL-terminated char array glint_gpu_tmpl_<name> (bytes, so no string-literal
# length limit applies), for src/gpu/glsl_gen.c.
set(text "/* generated from the .glsl files of src/gpu by src/gpu/embed.cmake: do not edit */\n")
string(REPLACE "|" ";" inputs "${INPUTS}")
foreach(in ${inputs})
  get_filename_component(name ${in} NAME_WE)
  file(READ ${in} hex HEX)
  string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," bytes "${hex}")
  string(APPEND text "extern const unsigned char glint_gpu_tmpl_${name}[];\n")
  string(APPEND text "const unsigned char glint_gpu_tmpl_${name}[] = {${bytes}0};\n")
endforeach()
file(WRITE ${OUT}.tmp "${text}")
file(RENAME ${OUT}.tmp ${OUT})
