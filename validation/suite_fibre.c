/* glint validation, experiment 4: the optical fibre through the tracer. */
#include "checker.h"

int main(void)
{
    return glint_val_suite_main("fibre", glint_val_check_fibre, "validation_fibre.csv");
}
