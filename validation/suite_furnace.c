/* glint validation, experiment 5: the white furnace through the tracer. */
#include "checker.h"

int main(void)
{
    return glint_val_suite_main("furnace", glint_val_check_furnace, "validation_furnace.csv");
}
