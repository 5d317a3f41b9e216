// POV-Ray 3.7 scene exported by glint 0.1.0 from pile-of-plates.yaml.
// Render: povray +I<this file> +O<out>.png +W161 +H121 -D -A +FN16 File_Gamma=1.0
// note: polarization
// note: spawn_offset
#version 3.7;

global_settings {
  assumed_gamma 1.0
  max_trace_level 9
  adc_bailout 0.01
  ambient_light rgb <1, 1, 1>
}

camera {
  perspective
  location <0, -1, 0>
  right <1.3305785123966942, 0, 0>
  up <0, 1, 0>
  direction <0, 0, 1>
  angle 60
  sky <0, 0, 1>
  look_at <1.5, 0, 0>
}

background { color rgb <0, 0, 0> }


// object 0 (line 26): material 'glass'
box { <-1000, 0, -1000>, <1000, 1, 1000>
  texture {
    pigment { color rgbt <0, 0, 0, 1> }
    finish {
      ambient rgb <0, 0, 0> emission 0 diffuse 0.6 brilliance 1
      phong 0 phong_size 40 specular 0
      reflection { 0, 1 fresnel on } conserve_energy
    }
  }
  interior { ior 1.5 }
}

// object 1 (line 27): material 'glass'
box { <-1000, 2, -1000>, <1000, 3, 1000>
  texture {
    pigment { color rgbt <0, 0, 0, 1> }
    finish {
      ambient rgb <0, 0, 0> emission 0 diffuse 0.6 brilliance 1
      phong 0 phong_size 40 specular 0
      reflection { 0, 1 fresnel on } conserve_energy
    }
  }
  interior { ior 1.5 }
}

// object 2 (line 28): material 'glass'
box { <-1000, 4, -1000>, <1000, 5, 1000>
  texture {
    pigment { color rgbt <0, 0, 0, 1> }
    finish {
      ambient rgb <0, 0, 0> emission 0 diffuse 0.6 brilliance 1
      phong 0 phong_size 40 specular 0
      reflection { 0, 1 fresnel on } conserve_energy
    }
  }
  interior { ior 1.5 }
}

// object 3 (line 29): material 'glass'
box { <-1000, 6, -1000>, <1000, 7, 1000>
  texture {
    pigment { color rgbt <0, 0, 0, 1> }
    finish {
      ambient rgb <0, 0, 0> emission 0 diffuse 0.6 brilliance 1
      phong 0 phong_size 40 specular 0
      reflection { 0, 1 fresnel on } conserve_energy
    }
  }
  interior { ior 1.5 }
}

// object 4 (line 30): material 'sky'
box { <-1000, 8, -1000>, <1000, 9, 1000>
  texture {
    pigment { checker rgbt <1, 1, 1, 0>, rgbt <0.6, 0.7, 0.9, 0> scale 2 }
    finish {
      ambient rgb <1, 1, 1> emission 0 diffuse 0 brilliance 1
      phong 0 phong_size 40 specular 0
      reflection { 0 }
    }
  }
  interior { ior 1 }
}

