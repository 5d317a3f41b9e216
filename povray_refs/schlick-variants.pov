// POV-Ray 3.7 scene exported by glint 0.1.0 from schlick-variants.yaml.
// Render: povray +I<this file> +O<out>.png +W640 +H480 -D -A +FN16 File_Gamma=1.0
// deviation: fresnel_schlick
// deviation: fresnel_schlick2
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
  location <0, 1.6, -7.5>
  right <1.3333333333333333, 0, 0>
  up <0, 1, 0>
  direction <0, 0, 1>
  angle 55
  sky <0, 1, 0>
  look_at <0, 1, 0>
}

background { color rgb <0.3, 0.45, 0.75> }

light_source { <-6, 10, -8> color rgb <1, 1, 1> }

// object 0 (line 29): material 'floor'
plane { <0, 1, 0>, 0
  texture {
    pigment { checker rgbt <0.95, 0.85, 0.6, 0>, rgbt <0.15, 0.1, 0.1, 0> scale 0.5 }
    finish {
      ambient rgb <0.1, 0.1, 0.1> emission 0 diffuse 0.75 brilliance 1
      phong 0 phong_size 40 specular 0
      reflection { 0 }
    }
  }
  interior { ior 1 }
}

// object 1 (line 30): material 'exact'
sphere { <-2.3, 1, 0>, 1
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

// object 2 (line 31): material 'schlick'
sphere { <0, 1, 0>, 1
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

// object 3 (line 32): material 'schlick2'
sphere { <2.3, 1, 0>, 1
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

