/* glint validation: polarization through the tracer (Stokes/Mueller). */
#include "checker.h"

int main(void)
{
    return glint_val_suite_main("polarization", glint_val_check_polarization,
                                "validation_polarization.csv");
}
