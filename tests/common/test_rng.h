/* glint test helpers: a small deterministic generator for random rays and
 * shapes (xorshift64*, Vigna 2016), the same sequence on every machine. Each
 * test file that includes it has its own state, seeded by the file. */
#ifndef GLINT_TEST_RNG_H
#define GLINT_TEST_RNG_H

#include <stdint.h>

static uint64_t glint_test_rng_state = 0x9e3779b97f4a7c15ull;

/* The next 64 random bits. */
static inline uint64_t glint_test_bits(void)
{
    glint_test_rng_state ^= glint_test_rng_state >> 12;
    glint_test_rng_state ^= glint_test_rng_state << 25;
    glint_test_rng_state ^= glint_test_rng_state >> 27;
    return glint_test_rng_state * 0x2545f4914f6cdd1dull;
}

/* Uniform in [0, 1). */
static inline double glint_test_rnd(void)
{
    return (double)(glint_test_bits() >> 11) * 0x1.0p-53;
}

/* Uniform in [-s, s). */
static inline double glint_test_sym(double s)
{
    return (2.0 * glint_test_rnd() - 1.0) * s;
}

#endif
