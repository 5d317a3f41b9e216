/* glint validation suite (d): Schlick and Schlick2 against exact Fresnel. */
#include "checker.h"

int main(void)
{
    return glint_val_suite_main("schlick", glint_val_check_schlick, "validation_schlick.csv");
}
