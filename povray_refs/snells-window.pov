// POV-Ray 3.7 scene exported by glint 0.1.0 from snells-window.yaml.
// Render: povray +I<this file> +O<out>.png +W640 +H480 -D -A +FN16 File_Gamma=1.0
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
  location <0, -1.5, 0>
  right <1.3333333333333333, 0, 0>
  up <0, 1, 0>
  direction <0, 0, 1>
  angle 130
  sky <0, 0, 1>
  look_at <0, 0, 0>
}

background { color rgb <0.75, 0.88, 1> }

light_source { <4, 12, -3> color rgb <1, 1, 1> }

// object 0 (line 37): material 'water'
plane { <0, 1, 0>, 0
  texture {
    pigment { color rgbt <0, 0, 0, 1> }
    finish {
      ambient rgb <0.1, 0.1, 0.1> emission 0 diffuse 0.6 brilliance 1
      phong 0 phong_size 40 specular 0
      reflection { 0 }
    }
  }
  interior { ior 1.333 }
}

// object 1 (line 38): material 'tiles'
plane { <0, 1, 0>, -4
  texture {
    pigment { checker rgbt <0.85, 0.95, 0.95, 0>, rgbt <0.1, 0.35, 0.55, 0> scale 1 }
    finish {
      ambient rgb <0.15, 0.15, 0.15> emission 0 diffuse 0.7 brilliance 1
      phong 0 phong_size 40 specular 0
      reflection { 0 }
    }
  }
  interior { ior 1 }
}

// object 2 (line 39): material 'red'
sphere { <5.5, -3.2, 3>, 0.8
  texture {
    pigment { color rgbt <0.8, 0.1, 0.1, 0> }
    finish {
      ambient rgb <0.125, 0.19999999999999998, 0.19999999999999998> emission 0 diffuse 1 brilliance 1
      phong 0.4 phong_size 30 specular 0
      reflection { 0 }
    }
  }
  interior { ior 1 }
}

// object 3 (line 40): material 'green'
sphere { <-4, -3, 6>, 1
  texture {
    pigment { color rgbt <0.1, 0.7, 0.15, 0> }
    finish {
      ambient rgb <0.19999999999999998, 0.14285714285714288, 0.13333333333333333> emission 0 diffuse 1 brilliance 1
      phong 0.4 phong_size 30 specular 0
      reflection { 0 }
    }
  }
  interior { ior 1 }
}

// object 4 (line 41): material 'orange'
sphere { <-6, -3.3, -5>, 0.7
  texture {
    pigment { color rgbt <0.9, 0.45, 0.05, 0> }
    finish {
      ambient rgb <0.11111111111111112, 0.11111111111111112, 0> emission 0 diffuse 1 brilliance 1
      phong 0.4 phong_size 30 specular 0
      reflection { 0 }
    }
  }
  interior { ior 1 }
}

// object 5 (line 42): material 'red'
sphere { <2, -3.4, -7>, 0.6
  texture {
    pigment { color rgbt <0.8, 0.1, 0.1, 0> }
    finish {
      ambient rgb <0.125, 0.19999999999999998, 0.19999999999999998> emission 0 diffuse 1 brilliance 1
      phong 0.4 phong_size 30 specular 0
      reflection { 0 }
    }
  }
  interior { ior 1 }
}

// object 6 (line 43): material 'sun'
sphere { <1.6, 4, 1.6>, 0.8
  texture {
    pigment { color rgbt <0.5, 0.45, 0.1, 0> }
    finish {
      ambient rgb <1.2, 1.1111111111111112, 1> emission 0 diffuse 1 brilliance 1
      phong 0 phong_size 40 specular 0
      reflection { 0 }
    }
  }
  interior { ior 1 }
}

