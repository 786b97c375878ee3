// EGL and OSMesa context creation (internal to the headless module; use context.hpp).
#pragma once

#include "context.hpp"

namespace slerpviz::headless_detail {

// Each returns null and sets error (without the backend's name prefix) on failure.
std::unique_ptr<HeadlessContext> createEglContext(std::string& error);
std::unique_ptr<HeadlessContext> createOsMesaContext(std::string& error);

} // namespace slerpviz::headless_detail
