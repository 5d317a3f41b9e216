/* glint validation, experiment 6: total internal reflection in a glass cube. */
#include "checker.h"

int main(void)
{
    return glint_val_suite_main("tir_cube", glint_val_check_tir_cube, "validation_tir_cube.csv");
}
