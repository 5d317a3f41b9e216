/* glint validation suite (a): Snell angles, residual, refracted directions. */
#include "checker.h"

int main(void)
{
    return glint_val_suite_main("snell", glint_val_check_snell, "validation_snell.csv");
}
