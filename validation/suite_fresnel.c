/* glint validation suite (c): exact Fresnel against MPFR. */
#include "checker.h"

int main(void)
{
    return glint_val_suite_main("fresnel", glint_val_check_fresnel, "validation_fresnel.csv");
}
