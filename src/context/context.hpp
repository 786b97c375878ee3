// Headless GL 3.3 core contexts, with no window and no display: EGL (Mesa's surfaceless platform,
// or the device platform on NVIDIA) first, OSMesa as the fallback. Never calls GLFW. The context
// is made current and glad's GL loader is loaded through it; render into an FBO (offscreen.hpp).
//
// Libraries are opened with dlopen, so a missing one is an error message, not a link failure:
// libEGL.so.1 ($SLERPVIZ_EGL_LIBRARY overrides) and libOSMesa.so.8 ($SLERPVIZ_OSMESA_LIBRARY).
// OSMesa is built in only where libOSMesa was found at build time (CMake's SLERPVIZ_WITH_OSMESA;
// Mesa 25.1 dropped it): without it, Auto is EGL alone and OsMesa an error that says so.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace slerpviz {

enum class HeadlessBackend { Auto, Egl, OsMesa };
std::optional<HeadlessBackend> parseHeadlessBackend(std::string_view name); // auto|egl|osmesa
const char* headlessBackendName(HeadlessBackend b);
// Whether this build has the backend (Egl and Auto always; OsMesa per SLERPVIZ_WITH_OSMESA).
bool headlessBackendBuilt(HeadlessBackend b);
// Why OsMesa is refused in a build without it (one sentence, for a user).
extern const char* const kOsMesaNotBuilt;
// The backends for a --backend flag's help: "auto (EGL, then OSMesa), egl, osmesa", or without
// OSMesa "auto (EGL), egl (osmesa: not built in)".
const char* headlessBackendsHelp();

class HeadlessContext {
public:
    virtual ~HeadlessContext() = default;
    HeadlessContext() = default;
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;

    virtual HeadlessBackend backend() const = 0; // Egl or OsMesa, never Auto
    // e.g. "EGL surfaceless (Mesa), llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Core Profile) Mesa 22.3.6"
    virtual std::string description() const = 0;
};

struct ContextResult {
    std::unique_ptr<HeadlessContext> context; // null on failure
    std::string error; // on failure: what failed, for every backend tried ("egl: ...; osmesa: ...")
};

// Auto tries EGL then OSMesa. The returned context is current on this thread with GL loaded.
ContextResult createHeadlessContext(HeadlessBackend backend);

} // namespace slerpviz
