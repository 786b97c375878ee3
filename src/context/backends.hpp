// EGL and OSMesa context creation (internal to the headless module; use context.hpp).
#pragma once

#include "context.hpp"

#ifndef SLERPVIZ_HAVE_OSMESA
#error "SLERPVIZ_HAVE_OSMESA (0 or 1) comes from CMake (SLERPVIZ_WITH_OSMESA)"
#endif

namespace slerpviz::headless_detail {

// Each returns null and sets error (without the backend's name prefix) on failure.
std::unique_ptr<HeadlessContext> createEglContext(std::string& error);
#if SLERPVIZ_HAVE_OSMESA
std::unique_ptr<HeadlessContext> createOsMesaContext(std::string& error);
#endif

} // namespace slerpviz::headless_detail
