glint_module_sources(GLINT_GEOM_SOURCES geom sphere.c shell.c plane.c box.c cylinder.c csg.c triangle.c cone.c transform.c shape.c
  frame.c offset.c
  bvh.c bvh_build.c shape_set.c tri_block.c cone_block.c)
