/* libFuzzer harness for the NFF reader (scene/load_nff.c): the contract and
 * the use of fuzz_scene.c (a failure says "fuzz.nff:LINE:COL: ", a scene that
 * loads is valid, exports and renders finite pixels), with
 * glint_scene_load_nff_string as the loader. Seeds: scenes/spd/ and
 * tests/fuzz/seeds/nff/. */
#include "scene/load_nff.h"

#define FUZZ_LOAD glint_scene_load_nff_string
#define FUZZ_NAME "fuzz.nff"
#include "fuzz_scene.c"
