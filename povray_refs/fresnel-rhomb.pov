// POV-Ray 3.7 scene exported by glint 0.1.0 from fresnel-rhomb.yaml.
// Render: povray +I<this file> +O<out>.png +W161 +H121 -D -A +FN16 File_Gamma=1.0
// deviation: beer_scope
// note: polarization
// note: spawn_offset
#version 3.7;

global_settings {
  assumed_gamma 1.0
  max_trace_level 6
  adc_bailout 0
  ambient_light rgb <1, 1, 1>
}

camera {
  perspective
  location <6.078123581758, 2.815809649961, 0>
  right <1.3305785123966942, 0, 0>
  up <0, 1, 0>
  direction <0, 0, 1>
  angle 50
  sky <0, 0, 1>
  look_at <2.816678247991, 0.5, 0>
}

background { color rgb <0, 0, 0> }


// object 0 (line 29): material 'glass'
intersection {
  box { <-20, 0, -1>, <20, 1, 1>
  }
  plane { <0.8153613334418748, 0.578952412489911, 0>, 2.586086738403 }
  plane { <-0.8153613334418748, -0.578952412489911, 0>, -0.289476206245 }
  texture {
    pigment { color rgbt <0, 0, 0, 1> }
    finish {
      ambient rgb <0, 0, 0> emission 0 diffuse 0.6 brilliance 1
      phong 0 phong_size 40 specular 0
      reflection { 0, 1 fresnel on } conserve_energy
    }
  }
  interior { ior 1.51 }
}

// object 1 (line 34): material 'mirror'
sphere { <-3.373100696722, -2.616671207141, -0.588348405415>, 1
  texture {
    pigment { color rgbt <0, 0, 0, 1> }
    finish {
      ambient rgb <0, 0, 0> emission 0 diffuse 0.6 brilliance 1
      phong 0 phong_size 40 specular 0
      reflection { 0, 1 fresnel on } conserve_energy
    }
  }
  interior { ior 1.5 fade_power 1000 fade_distance 1 fade_color rgb <-9999, -9999, -9999> }
}

// object 2 (line 35): material 'sky'
sphere { <-11.559335293289, 1.89847491017, 7.832567422374>, 3
  texture {
    pigment { color rgbt <1, 1, 1, 0> }
    finish {
      ambient rgb <1, 1, 1> emission 0 diffuse 0 brilliance 1
      phong 0 phong_size 40 specular 0
      reflection { 0 }
    }
  }
  interior { ior 1 }
}

