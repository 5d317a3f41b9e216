// POV-Ray 3.7 scene exported by glint 0.1.0 from glass-prism.yaml.
// Render: povray +I<this file> +O<out>.png +W640 +H480 -D -A +FN16 File_Gamma=1.0
// note: spawn_offset
#version 3.7;

global_settings {
  assumed_gamma 1.0
  max_trace_level 11
  adc_bailout 0
  ambient_light rgb <1, 1, 1>
}

camera {
  perspective
  location <0, 1.6, -7>
  right <1.3333333333333333, 0, 0>
  up <0, 1, 0>
  direction <0, 0, 1>
  angle 40
  sky <0, 1, 0>
  look_at <0, 1, 0>
}

background { color rgb <0.25, 0.35, 0.55> }

light_source { <-5, 9, -6> color rgb <1, 1, 1> }

// object 0 (line 23): material 'floor'
plane { <0, 1, 0>, 0
  texture {
    pigment { checker rgbt <0.9, 0.9, 0.9, 0>, rgbt <0.15, 0.15, 0.15, 0> scale 0.5 }
    finish {
      ambient rgb <0.1, 0.1, 0.1> emission 0 diffuse 0.7 brilliance 1
      phong 0 phong_size 40 specular 0
      reflection { 0 }
    }
  }
  interior { ior 1 }
}

// object 1 (line 24): material 'glass'
intersection {
  box { <-3, 0, -1.2>, <3, 3, 1.2>
  }
  plane { <-0.8660254037844387, 0.5000000000000001, 0>, 1.1 }
  plane { <0.8660254037844387, 0.5000000000000001, 0>, 1.1 }
  matrix <0.9063077870366499, 0, -0.42261826174069944, 0, 1, 0, 0.42261826174069944, 0, 0.9063077870366499, 0, 0.05, 0>
  texture {
    pigment { color rgbt <0, 0, 0, 1> }
    finish {
      ambient rgb <0.1, 0.1, 0.1> emission 0 diffuse 0.6 brilliance 1
      phong 0 phong_size 40 specular 0
      reflection { 0, 1 fresnel on } conserve_energy
    }
  }
  interior { ior 1.5 }
}

