// Keeps the GL libraries and drivers loaded until the process exits.
//
// Mesa dlcloses its DRI driver (swrast_dri.so, llvmpipe) at eglTerminate; GLFW (glfwTerminate)
// dlcloses libGL.so.1. What those allocated then belongs to
// an unloaded, nameless module, so LeakSanitizer can neither symbolise it nor match it against the
// drivers' suppressions (tests/sanitizer/lsan.supp), and reports it as a leak of ours. One extra
// reference to each, never released, keeps the modules mapped and named. Call it before the
// context is made (for libGL) and again once it is current (for the driver it loaded).
#pragma once

#include <dlfcn.h>
#include <link.h>

#include <cstring>

namespace slerpviz {

inline void pinGlLibraries() {
    for (const char* lib : {"libGL.so.1", "libEGL.so.1", "libGLX.so.0", "libGLdispatch.so.0"})
        (void)dlopen(lib, RTLD_LAZY | RTLD_LOCAL); // a missing one is not an error here
    // Every driver module loaded by now: RTLD_NOLOAD only adds a reference to a loaded one.
    dl_iterate_phdr(
        [](dl_phdr_info* info, size_t, void*) {
            const char* name = info->dlpi_name;
            if (name && (std::strstr(name, "_dri.so") || std::strstr(name, "libgallium") ||
                         std::strstr(name, "libOSMesa") || std::strstr(name, "libEGL_mesa") ||
                         std::strstr(name, "libGLX_mesa")))
                (void)dlopen(name, RTLD_LAZY | RTLD_NOLOAD);
            return 0;
        },
        nullptr);
}

} // namespace slerpviz
