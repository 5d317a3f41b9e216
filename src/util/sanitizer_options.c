/* glint util: the AddressSanitizer defaults of every sanitized executable.
 * Compiled into each executable of a GLINT_SANITIZE build only (CMakeLists.txt,
 * glint_target_flags), never into libglint or a Release binary. ASan reads these
 * before $ASAN_OPTIONS, so a user's setting still wins.
 *
 * intercept_tls_get_addr=0: up to gcc 13 (LLVM 16) the runtime's __tls_get_addr
 * interceptor takes a dynamic TLS block for one with glibc 2.19's header when its
 * address modulo 4096 equals that header's size, and reads the two words before it
 * as the block's start and size. glibc >= 2.25 has no such header, so a block that
 * malloc places there by chance makes LeakSanitizer scan a bogus range at exit:
 * "Tracer caught signal 11 ... LeakSanitizer has encountered a fatal error", now and
 * then, in processes that dlopen libraries with TLS (OpenImageIO's tree, Mesa's
 * llvmpipe). Without the interceptor those blocks are still found: glibc allocates
 * them with malloc and the thread's DTV points to them, so LeakSanitizer reaches
 * them as live heap, and what they point to is not reported as leaked. */
const char *__asan_default_options(void);

__attribute__((used, visibility("default"), no_sanitize("address", "undefined")))
const char *__asan_default_options(void)
{
    return "intercept_tls_get_addr=0";
}
