/* glint limits: the one definition of every size limit that both a scene file and
 * the command line can set (image size, recursion depth, samples, threads). The
 * loader, the CLI and the renderer all check against these. */
#ifndef GLINT_LIMITS_H
#define GLINT_LIMITS_H

/* Largest image glint renders, in pixels, whether the size comes from a scene file
 * or the command line: 1e8 pixels of float RGB is 1.2 GB, which leaves room for the
 * PNG/EXR copies on the 24 GiB machines glint runs on. */
#define GLINT_IMAGE_MAX_PIXELS 100000000LL

/* Largest image side: OpenEXR and PNG take any int, 65536 keeps width * height *
 * channels within size_t arithmetic checks on every platform glint builds on. */
#define GLINT_IMAGE_MAX_SIDE 65536

/* Deepest recursion (secondary generations): the course scenes need at most 10 and
 * the study goes to 32; beyond 64 a Whitted tree of 2^64 nodes cannot be traced. */
#define GLINT_DEPTH_MAX 64

/* Most samples per pixel: 4096 is a converged reference for any course scene. */
#define GLINT_SPP_MAX 4096

/* Most worker threads: more than any machine glint runs on has cores. */
#define GLINT_THREADS_MAX 256

#endif
