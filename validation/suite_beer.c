/* glint validation suite (e): Beer-Lambert falloff. */
#include "checker.h"

int main(void)
{
    return glint_val_suite_main("beer", glint_val_check_beer, "validation_beer.csv");
}
