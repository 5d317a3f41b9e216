/* glint clock: the one wall clock of glint's timings (render, cost study, report,
 * external programs). CLOCK_MONOTONIC, so a clock step (NTP, the user) never makes a
 * time negative. */
#ifndef GLINT_CLOCK_H
#define GLINT_CLOCK_H

#ifdef __cplusplus
extern "C" {
#endif

/* Seconds since an arbitrary fixed point; only differences mean anything. */
double glint_clock_now(void);

#ifdef __cplusplus
}
#endif

#endif
