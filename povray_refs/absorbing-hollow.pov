// POV-Ray 3.7 scene exported by glint 0.1.0 from absorbing-hollow.yaml.
// Render: povray +I<this file> +O<out>.png +W640 +H480 -D -A +FN16 File_Gamma=1.0
// deviation: beer_scope
// deviation: beer_nested
// deviation: fresnel_nested
// note: spawn_offset
#version 3.7;

global_settings {
  assumed_gamma 1.0
  max_trace_level 9
  adc_bailout 0.004
  ambient_light rgb <1, 1, 1>
}

camera {
  perspective
  location <0, 1.25, -6>
  right <1.3333333333333333, 0, 0>
  up <0, 1, 0>
  direction <0, 0, 1>
  angle 45
  sky <0, 1, 0>
  look_at <0, 1.25, 0>
}

background { color rgb <0.9, 0.92, 1> }

light_source { <-5, 8, -6> color rgb <1, 1, 1> }

// object 0 (line 35): material 'floor'
plane { <0, 1, 0>, 0
  texture {
    pigment { checker rgbt <0.9, 0.9, 0.9, 0>, rgbt <0.15, 0.15, 0.15, 0> scale 0.5 }
    finish {
      ambient rgb <0.1, 0.1, 0.1> emission 0 diffuse 0.7 brilliance 1
      phong 0 phong_size 40 specular 0
      reflection { 0 }
    }
  }
  interior { ior 1 }
}

// object 1 (line 36): material 'glass'
sphere { <0, 1.25, 0>, 1.2
  texture {
    pigment { color rgbt <0, 0, 0, 1> }
    finish {
      ambient rgb <0.1, 0.1, 0.1> emission 0 diffuse 0.6 brilliance 1
      phong 0 phong_size 40 specular 0
      reflection { 0, 1 fresnel on } conserve_energy
    }
  }
  interior { ior 1.5 fade_power 1000 fade_distance 1 fade_color rgb <0.7, 0.95, 0.75> }
}
// object 1: fill 'liquid' (the cavity)
sphere { <0, 1.25, 0>, 1.1199999999999999
  texture {
    pigment { color rgbt <0, 0, 0, 1> }
    finish {
      ambient rgb <0.1, 0.1, 0.1> emission 0 diffuse 0.6 brilliance 1
      phong 0 phong_size 40 specular 0
      reflection { 0, 1 fresnel on } conserve_energy
    }
  }
  interior { ior 1.333 fade_power 1000 fade_distance 1 fade_color rgb <0.85, 0.19999999999999996, -0.6000000000000001> }
}

