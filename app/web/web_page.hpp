// What the web page's main tells the browser's platform part (window_platform_web.cpp).
#pragma once

namespace slerpviz {

// --size was given: the canvas keeps that size (in device pixels) instead of filling the page.
extern bool fixedCanvasSize;

} // namespace slerpviz
