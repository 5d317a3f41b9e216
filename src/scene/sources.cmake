glint_module_sources(GLINT_SCENE_SOURCES scene scene.c load.c load_tree.c load_table.c
  load_field.c load_nff.c spd.c save_yaml.c load_transform.c load_csg.c load_markdown.c pairs.c effects.c)
