/* glint validation suite (b): critical angles and TIR classification. */
#include "checker.h"

int main(void)
{
    return glint_val_suite_main("critical", glint_val_check_critical,
                                "validation_critical.csv");
}
