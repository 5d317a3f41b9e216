// POV-Ray 3.7 scene exported by glint 0.1.0 from fresnel-vs-r0.yaml.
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
  location <0, 1.05, -6>
  right <1.3333333333333333, 0, 0>
  up <0, 1, 0>
  direction <0, 0, 1>
  angle 50
  sky <0, 1, 0>
  look_at <0, 1.05, 0>
}

background { color rgb <0.35, 0.55, 0.9> }

light_source { <-6, 10, -8> color rgb <1, 1, 1> }

// object 0 (line 32): material 'floor'
plane { <0, 1, 0>, 0
  texture {
    pigment { checker rgbt <0.95, 0.95, 0.95, 0>, rgbt <0.1, 0.1, 0.1, 0> scale 0.5 }
    finish {
      ambient rgb <0.1, 0.1, 0.1> emission 0 diffuse 0.75 brilliance 1
      phong 0 phong_size 40 specular 0
      reflection { 0 }
    }
  }
  interior { ior 1 }
}

// object 1 (line 33): material 'fresnel'
sphere { <-1.3, 1.05, 0>, 1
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

// object 2 (line 34): material 'constant'
sphere { <1.3, 1.05, 0>, 1
  texture {
    pigment { color rgbt <0, 0, 0, 1> }
    finish {
      ambient rgb <0.1, 0.1, 0.1> emission 0 diffuse 0.6 brilliance 1
      phong 0 phong_size 40 specular 0
      reflection { 0.04000000000000001 } conserve_energy
    }
  }
  interior { ior 1.5 }
}

