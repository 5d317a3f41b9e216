/* glint validation, experiment 2: prisms through the tracer. */
#include "checker.h"

int main(void)
{
    return glint_val_suite_main("prism", glint_val_check_prism, "validation_prism.csv");
}
