/* glint validation, experiment 1: the glass slab through the tracer. */
#include "checker.h"

int main(void)
{
    return glint_val_suite_main("slab", glint_val_check_slab, "validation_slab.csv");
}
