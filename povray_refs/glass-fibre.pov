// POV-Ray 3.7 scene exported by glint 0.1.0 from glass-fibre.yaml.
// Render: povray +I<this file> +O<out>.png +W640 +H480 -D -A +FN16 File_Gamma=1.0
// deviation: fresnel_nested
// deviation: fresnel_nested
// note: spawn_offset
#version 3.7;

global_settings {
  assumed_gamma 1.0
  max_trace_level 41
  adc_bailout 0.001
  ambient_light rgb <1, 1, 1>
}

camera {
  perspective
  location <-6.5, 1.2, -2.2>
  right <1.3333333333333333, 0, 0>
  up <0, 1, 0>
  direction <0, 0, 1>
  angle 40
  sky <0, 1, 0>
  look_at <-4, 0, 0>
}

background { color rgb <0.02, 0.02, 0.04> }

light_source { <-6, 8, -6> color rgb <0.6, 0.6, 0.6> }

// object 0 (line 28): material 'floor'
plane { <0, 1, 0>, -1.3
  texture {
    pigment { checker rgbt <0.5, 0.5, 0.5, 0>, rgbt <0.1, 0.1, 0.1, 0> scale 0.5 }
    finish {
      ambient rgb <0.05, 0.05, 0.05> emission 0 diffuse 0.6 brilliance 1
      phong 0 phong_size 40 specular 0
      reflection { 0 }
    }
  }
  interior { ior 1 }
}

// object 1 (line 29): material 'lamp'
sphere { <5.4, 0, 0>, 1.2
  texture {
    pigment { color rgbt <1, 1, 1, 0> }
    finish {
      ambient rgb <1, 0.95, 0.8> emission 0 diffuse 0 brilliance 1
      phong 0 phong_size 40 specular 0
      reflection { 0 }
    }
  }
  interior { ior 1 }
}

// object 2 (line 30): material 'cladding'
cylinder { <-4, 0, 0>, <4, 0, 0>, 0.3
  texture {
    pigment { color rgbt <0, 0, 0, 1> }
    finish {
      ambient rgb <0.1, 0.1, 0.1> emission 0 diffuse 0.6 brilliance 1
      phong 0 phong_size 40 specular 0
      reflection { 0, 1 fresnel on } conserve_energy
    }
  }
  interior { ior 1.4 }
}

// object 3 (line 31): material 'core'
cylinder { <-3.99, 0, 0>, <3.99, 0, 0>, 0.2
  texture {
    pigment { color rgbt <0, 0, 0, 1> }
    finish {
      ambient rgb <0.1, 0.1, 0.1> emission 0 diffuse 0.6 brilliance 1
      phong 0 phong_size 40 specular 0
      reflection { 0, 1 fresnel on } conserve_energy
    }
  }
  interior { ior 1.62 }
}

