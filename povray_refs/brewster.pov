// POV-Ray 3.7 scene exported by glint 0.1.0 from brewster.yaml.
// Render: povray +I<this file> +O<out>.png +W161 +H121 -D -A +FN16 File_Gamma=1.0
// note: polarization
// note: spawn_offset
#version 3.7;

global_settings {
  assumed_gamma 1.0
  max_trace_level 5
  adc_bailout 0
  ambient_light rgb <1, 1, 1>
}

camera {
  perspective
  location <0, 2, -3>
  right <1.3305785123966942, 0, 0>
  up <0, 1, 0>
  direction <0, 0, 1>
  angle 50
  sky <0, 1, 0>
  look_at <0, 0, 0>
}

background { color rgb <0.9, 0.9, 0.9> }


// object 0 (line 23): material 'glass'
plane { <0, 1, 0>, 0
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

// object 1 (line 24): material 'black'
plane { <0, 1, 0>, -1
  texture {
    pigment { color rgbt <1, 1, 1, 0> }
    finish {
      ambient rgb <0, 0, 0> emission 0 diffuse 0 brilliance 1
      phong 0 phong_size 40 specular 0
      reflection { 0 }
    }
  }
  interior { ior 1 }
}

