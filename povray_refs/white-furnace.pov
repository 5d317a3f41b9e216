// POV-Ray 3.7 scene exported by glint 0.1.0 from white-furnace.yaml.
// Render: povray +I<this file> +O<out>.png +W320 +H240 -D -A +FN16 File_Gamma=1.0
// note: spawn_offset
#version 3.7;

global_settings {
  assumed_gamma 1.0
  max_trace_level 13
  adc_bailout 1e-06
  ambient_light rgb <1, 1, 1>
}

camera {
  perspective
  location <0, 1.5, -6>
  right <1.3333333333333333, 0, 0>
  up <0, 1, 0>
  direction <0, 0, 1>
  angle 50
  sky <0, 1, 0>
  look_at <0, 0.5, 0>
}

background { color rgb <0.5, 0.5, 0.5> }


// object 0 (line 18): material 'glass'
sphere { <-1.6, 0.8, 0>, 0.8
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

// object 1 (line 19): material 'water'
sphere { <0, 0.8, 0.5>, 0.7
  texture {
    pigment { color rgbt <0, 0, 0, 1> }
    finish {
      ambient rgb <0.1, 0.1, 0.1> emission 0 diffuse 0.6 brilliance 1
      phong 0 phong_size 40 specular 0
      reflection { 0, 1 fresnel on } conserve_energy
    }
  }
  interior { ior 1.33 }
}

// object 2 (line 20): material 'diamond'
sphere { <1.6, 0.8, 0>, 0.8
  texture {
    pigment { color rgbt <0, 0, 0, 1> }
    finish {
      ambient rgb <0.1, 0.1, 0.1> emission 0 diffuse 0.6 brilliance 1
      phong 0 phong_size 40 specular 0
      reflection { 0, 1 fresnel on } conserve_energy
    }
  }
  interior { ior 2.42 }
}

// object 3 (line 21): material 'glass'
box { <-2.5, -0.6, -1>, <2.5, -0.2, 2>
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

