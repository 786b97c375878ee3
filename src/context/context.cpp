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
    return r;
}

} // namespace slerpviz
