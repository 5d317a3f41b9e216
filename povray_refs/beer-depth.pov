// POV-Ray 3.7 scene exported by glint 0.1.0 from beer-depth.yaml.
// Render: povray +I<this file> +O<out>.png +W640 +H480 -D -A +FN16 File_Gamma=1.0
// deviation: ior_matched
// deviation: ior_matched
// deviation: ior_matched
// deviation: ior_matched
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
  location <0, 1, -8>
  right <1.3333333333333333, 0, 0>
  up <0, 1, 0>
  direction <0, 0, 1>
  angle 50
  sky <0, 1, 0>
  look_at <0, 1, 0>
}

background { color rgb <0.95, 0.95, 0.95> }

light_source { <-5, 9, -7> color rgb <1, 1, 1> }

// object 0 (line 26): material 'floor'
plane { <0, 1, 0>, 0
  texture {
    pigment { checker rgbt <0.95, 0.95, 0.95, 0>, rgbt <0.2, 0.2, 0.2, 0> scale 0.5 }
    finish {
      ambient rgb <0.1, 0.1, 0.1> emission 0 diffuse 0.75 brilliance 1
      phong 0 phong_size 40 specular 0
      reflection { 0 }
    }
  }
  interior { ior 1 }
}

// object 1 (line 27): material 'dye'
sphere { <-3.2, 1.3, 0>, 0.3
  texture {
    pigment { color rgbt <0, 0, 0, 1> }
    finish {
      ambient rgb <0.1, 0.1, 0.1> emission 0 diffuse 0.6 brilliance 1
      phong 0 phong_size 40 specular 0
      reflection { 0 }
    }
  }
  interior { ior 1 fade_power 1000 fade_distance 1 fade_color rgb <-0.19999999999999996, 0.5, 0.85> }
}

// object 2 (line 28): material 'dye'
sphere { <-1.9, 1.3, 0>, 0.6
  texture {
    pigment { color rgbt <0, 0, 0, 1> }
    finish {
      ambient rgb <0.1, 0.1, 0.1> emission 0 diffuse 0.6 brilliance 1
      phong 0 phong_size 40 specular 0
      reflection { 0 }
    }
  }
  interior { ior 1 fade_power 1000 fade_distance 1 fade_color rgb <-0.19999999999999996, 0.5, 0.85> }
}

// object 3 (line 29): material 'dye'
sphere { <-0.1, 1.3, 0>, 0.9
  texture {
    pigment { color rgbt <0, 0, 0, 1> }
    finish {
      ambient rgb <0.1, 0.1, 0.1> emission 0 diffuse 0.6 brilliance 1
      phong 0 phong_size 40 specular 0
      reflection { 0 }
    }
  }
  interior { ior 1 fade_power 1000 fade_distance 1 fade_color rgb <-0.19999999999999996, 0.5, 0.85> }
}

// object 4 (line 30): material 'dye'
sphere { <2.35, 1.3, 0>, 1.2
  texture {
    pigment { color rgbt <0, 0, 0, 1> }
    finish {
      ambient rgb <0.1, 0.1, 0.1> emission 0 diffuse 0.6 brilliance 1
      phong 0 phong_size 40 specular 0
      reflection { 0 }
    }
  }
  interior { ior 1 fade_power 1000 fade_distance 1 fade_color rgb <-0.19999999999999996, 0.5, 0.85> }
}

