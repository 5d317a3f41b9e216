// POV-Ray 3.7 scene exported by glint 0.1.0 from crossed-brewster.yaml.
// Render: povray +I<this file> +O<out>.png +W320 +H240 -D -A +FN16 File_Gamma=1.0
// deviation: beer_scope
// deviation: beer_scope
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
  location <-13.23441056, 5.514337733, 6.390532544>
  right <1.3333333333333333, 0, 0>
  up <0, 1, 0>
  direction <0, 0, 1>
  angle 40
  sky <0, 1, 0>
  look_at <-7.384615385, 3.076923077, 0>
}

background { color rgb <1, 1, 1> }


// object 0 (line 33): material 'glass'
sphere { <0, -3, 0>, 3
  texture {
    pigment { color rgbt <0, 0, 0, 1> }
    finish {
      ambient rgb <0, 0, 0> emission 0 diffuse 0.6 brilliance 1
      phong 0 phong_size 40 specular 0
      reflection { 0, 1 fresnel on } conserve_energy
    }
  }
  interior { ior 2.4 fade_power 1000 fade_distance 1 fade_color rgb <-999, -999, -999> }
}

// object 1 (line 34): material 'glass'
sphere { <-9.514792899, 3.964497041, -5.538461538>, 6
  texture {
    pigment { color rgbt <0, 0, 0, 1> }
    finish {
      ambient rgb <0, 0, 0> emission 0 diffuse 0.6 brilliance 1
      phong 0 phong_size 40 specular 0
      reflection { 0, 1 fresnel on } conserve_energy
    }
  }
  interior { ior 2.4 fade_power 1000 fade_distance 1 fade_color rgb <-999, -999, -999> }
}

// object 2 (line 35): material 'floor'
plane { <0, 1, 0>, -12
  texture {
    pigment { checker rgbt <0.8, 0.8, 0.8, 0>, rgbt <0.2, 0.2, 0.2, 0> scale 1 }
    finish {
      ambient rgb <1, 1, 1> emission 0 diffuse 0 brilliance 1
      phong 0 phong_size 40 specular 0
      reflection { 0 }
    }
  }
  interior { ior 1 }
}

