/* glint validation, experiment 3: the thick lens through the tracer. */
#include "checker.h"

int main(void)
{
    return glint_val_suite_main("lens", glint_val_check_lens, "validation_lens.csv");
}
