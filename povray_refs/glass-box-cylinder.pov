// POV-Ray 3.7 scene exported by glint 0.1.0 from glass-box-cylinder.yaml.
// Render: povray +I<this file> +O<out>.png +W640 +H480 -D -A +FN16 File_Gamma=1.0
// note: spawn_offset
#version 3.7;

global_settings {
  assumed_gamma 1.0
  max_trace_level 9
  adc_bailout 0
  ambient_light rgb <1, 1, 1>
}

camera {
  perspective
  location <0, 2.6, -7>
  right <1.3333333333333333, 0, 0>
  up <0, 1, 0>
  direction <0, 0, 1>
  angle 55
  sky <0, 1, 0>
  look_at <0, 0.6, 0>
}

background { color rgb <0.25, 0.35, 0.55> }

light_source { <-6, 10, -9> color rgb <1, 1, 1> }

// object 0 (line 27): material 'floor'
plane { <0, 1, 0>, 0
  texture {
    pigment { checker rgbt <0.9, 0.9, 0.9, 0>, rgbt <0.15, 0.15, 0.15, 0> scale 1 }
    finish {
      ambient rgb <0.1, 0.1, 0.1> emission 0 diffuse 0.7 brilliance 1
      phong 0 phong_size 40 specular 0
      reflection { 0 }
    }
  }
  interior { ior 1 }
}

// object 1 (line 28): material 'glass'
box { <-1, -0.01, -0.6>, <1, 1.19, 0.6>
  matrix <0.9063077870366499, 0, -0.42261826174069944, 0, 1, 0, 0.42261826174069944, 0, 0.9063077870366499, -1.7, 0, 0.4>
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

// object 2 (line 33): material 'glass'
cylinder { <-1.1, 0, 0>, <1.1, 0, 0>, 0.6
  matrix <0.8191520442889918, 0, 0.573576436351046, 0, 1, 0, -0.573576436351046, 0, 0.8191520442889918, 1.7, 0.59, 0.4>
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

