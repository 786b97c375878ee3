// Backend choice for headless contexts.
#include "context.hpp"
#include "library_pin.hpp"

#include "backends.hpp"

namespace slerpviz {

std::optional<HeadlessBackend> parseHeadlessBackend(std::string_view name) {
    if (name == "auto") return HeadlessBackend::Auto;
    if (name == "egl") return HeadlessBackend::Egl;
    if (name == "osmesa") return HeadlessBackend::OsMesa;
    return std::nullopt;
}

const char* headlessBackendName(HeadlessBackend b) {
    switch (b) {
    case HeadlessBackend::Auto: return "auto";
    case HeadlessBackend::Egl: return "egl";
    case HeadlessBackend::OsMesa: return "osmesa";
    }
    return "?";
}

bool headlessBackendBuilt(HeadlessBackend b) { return b != HeadlessBackend::OsMesa || SLERPVIZ_HAVE_OSMESA; }

const char* const kOsMesaNotBuilt =
    "not built in: this slerpviz was built without OSMesa (SLERPVIZ_WITH_OSMESA=OFF, or no libOSMesa "
    "at build time; Mesa 25.1 and later have none); use EGL (--backend egl or auto)";

const char* headlessBackendsHelp() {
    return SLERPVIZ_HAVE_OSMESA ? "auto (EGL, then OSMesa), egl, osmesa" : "auto (EGL), egl (osmesa: not built in)";
}

ContextResult createHeadlessContext(HeadlessBackend backend) {
    pinGlLibraries();
    ContextResult r;
    std::string err;
    if (backend == HeadlessBackend::Auto || backend == HeadlessBackend::Egl) {
        r.context = headless_detail::createEglContext(err);
        if (r.context) {
            pinGlLibraries(); // now the driver EGL loaded
            return r;
        }
        r.error = "egl: " + err;
    }
    if (backend == HeadlessBackend::OsMesa && !headlessBackendBuilt(backend)) {
        r.error = std::string("osmesa: ") + kOsMesaNotBuilt;
        return r;
    }
#if SLERPVIZ_HAVE_OSMESA
    if (backend == HeadlessBackend::Auto || backend == HeadlessBackend::OsMesa) {
        err.clear();
        r.context = headless_detail::createOsMesaContext(err);
        if (r.context) {
            pinGlLibraries();
            r.error.clear();
            return r;
        }
        r.error += (r.error.empty() ? "" : "; ") + std::string("osmesa: ") + err;
    }
#else
    if (backend == HeadlessBackend::Auto) r.error += "; osmesa: not built in";
#endif
    return r;
}

} // namespace slerpviz
