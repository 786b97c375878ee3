// Turning a read-back image the ordinary way up (image.hpp).
#include "image.hpp"

#include <cstring>

namespace slerpviz {

void toTopDown(Image& img) {
    if (!img.bottomUp) return;
    const size_t row = size_t(img.width) * 4;
    std::vector<std::uint8_t> upper(row);
    for (int y = 0; y < img.height / 2; ++y) { // swap row y with its mirror
        std::uint8_t* a = img.rgba.data() + size_t(y) * row;
        std::uint8_t* b = img.rgba.data() + size_t(img.height - 1 - y) * row;
        std::memcpy(upper.data(), a, row);
        std::memcpy(a, b, row);
        std::memcpy(b, upper.data(), row);
    }
    // The background is opaque: blended overlays must not leave a partly transparent image.
    for (size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
    img.bottomUp = false;
}

} // namespace slerpviz
