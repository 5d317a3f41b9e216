// glint image: the boundary rule of the C++ bridges (image_io.cpp, compare.cpp):
// no C++ exception crosses into C. Each extern "C" function runs its body
// through glint_image_guard, so that a failed allocation anywhere inside
// (std::vector, std::string, OpenImageIO's buffers) is GLINT_ENOMEM, the one
// out-of-memory status of util/error.h, and any other exception a library
// throws is GLINT_EIO with its text, instead of std::terminate.
#ifndef GLINT_IMAGE_CXX_GUARD_HPP
#define GLINT_IMAGE_CXX_GUARD_HPP

#include <exception>
#include <new>

extern "C" {
#include "util/error.h"
}

// what names the file or the operation, for the message.
template <class Body>
glint_status glint_image_guard(const char *what, struct glint_error *err, Body &&body) noexcept
{
    try {
        return body();
    } catch (const std::bad_alloc &) {
        return glint_error_set(err, GLINT_ENOMEM, "%s: out of memory.", what ? what : "image");
    } catch (const std::exception &e) {
        return glint_error_set(err, GLINT_EIO, "%s: %s", what ? what : "image", e.what());
    }
}

#endif
