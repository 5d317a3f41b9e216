/* glint GLSL back end: the layout of the scene buffer the shader reads (one array
 * of reals: float for fp32, double for fp64) and of its counters. The one
 * definition both sides use: glsl_scene.c packs by these offsets and glsl_gen.c
 * writes them into the shader as #defines, so the two can never disagree. */
#ifndef GLINT_GPU_GLSL_LAYOUT_H
#define GLINT_GPU_GLSL_LAYOUT_H

/* header: camera basis (render/camera.h), image size, background, settings */
#define GLINT_SC_CAM_ORIGIN 0
#define GLINT_SC_CAM_DIR 3
#define GLINT_SC_CAM_RIGHT 6
#define GLINT_SC_CAM_UP 9
#define GLINT_SC_WIDTH 12
#define GLINT_SC_HEIGHT 13
#define GLINT_SC_BACKGROUND 14
#define GLINT_SC_AMBIENT_IOR 17
#define GLINT_SC_OFFSET_MODE 18
#define GLINT_SC_OFFSET_EPS 19
#define GLINT_SC_OBJECT_COUNT 20
#define GLINT_SC_LIGHT_COUNT 21
#define GLINT_SC_THRESHOLD 22
#define GLINT_SC_EFFECTS 23    /* the effect mask of scene/effects.h */
#define GLINT_SC_SHADOW_MODE 24
#define GLINT_SC_OBJECTS 25    /* index of the first object record */
#define GLINT_SC_MATERIALS 26  /* ... material record */
#define GLINT_SC_LIGHTS 27     /* ... light record */
#define GLINT_SC_CAMERA_MEDIA 28 /* count, then (object, material) pairs */
#define GLINT_SC_HEADER_SIZE (GLINT_SC_CAMERA_MEDIA + 1 + 2 * GLINT_MEDIUM_STACK_MAX)

/* object record: kind, materials, centre (or plane normal), radius (or offset) */
#define GLINT_OB_KIND 0
#define GLINT_OB_MATERIAL 1
#define GLINT_OB_FILL 2
#define GLINT_OB_VEC 3
#define GLINT_OB_RADIUS 6
#define GLINT_OB_THICKNESS 7
#define GLINT_SC_OBJECT_STRIDE 8

/* material record (scene/scene.h: struct glint_material) */
#define GLINT_MA_KA 0
#define GLINT_MA_KD 3
#define GLINT_MA_KS 6
#define GLINT_MA_SHININESS 9
#define GLINT_MA_REFLECT 10
#define GLINT_MA_REFRACT 11
#define GLINT_MA_IOR 12
#define GLINT_MA_ABSORPTION 13
#define GLINT_MA_FRESNEL 16
#define GLINT_MA_HAS_CHECKER 17
#define GLINT_MA_CHECKER_A 18
#define GLINT_MA_CHECKER_B 21
#define GLINT_MA_CHECKER_SIZE 24
#define GLINT_SC_MATERIAL_STRIDE 25

/* light record: position, colour */
#define GLINT_SC_LIGHT_STRIDE 6

/* the counters buffer (uint each): the ray statistics of render/render.h the shader
 * can count */
#define GLINT_GPU_COUNT_PRIMARY 0
#define GLINT_GPU_COUNT_SHADOW 1
#define GLINT_GPU_COUNT_REFLECTED 2
#define GLINT_GPU_COUNT_REFRACTED 3
#define GLINT_GPU_COUNT_TIR 4
#define GLINT_GPU_COUNT_DEPTH_LIMITED 5
#define GLINT_GPU_COUNT_MEDIUM_OVERFLOW 6
#define GLINT_GPU_COUNT_NONFINITE 7
#define GLINT_GPU_COUNTER_COUNT 8

#endif
