// JPEG through stb_image_write (Debian's libstb), PNG through PngEncoder.
#include "image_file.hpp"

#include <stb_image_write.h>

#include <cstring>

namespace slerpviz {

const char* imageFormatName(ImageFormat f) {
    return f == ImageFormat::Jpeg ? "JPEG" : "PNG";
}

const std::vector<std::uint8_t>& ImageEncoder::encode(const Image& img, ImageFormat format) {
    if (format == ImageFormat::Png) return png_.encode(img);
    jpeg_.clear();
    const size_t w = size_t(img.width > 0 ? img.width : 0),
                 h = size_t(img.height > 0 ? img.height : 0);
    if (w == 0 || h == 0 || img.rgba.size() < w * h * 4) return jpeg_;
    // RGB rows top-down: stb's own flag for bottom-up rows is one global for every thread.
    rgb_.resize(w * h * 3);
    for (size_t y = 0; y < h; ++y) {
        const std::uint8_t* s = &img.rgba[(img.bottomUp ? h - 1 - y : y) * w * 4];
        std::uint8_t* d = &rgb_[y * w * 3];
        for (size_t x = 0; x < w; ++x, s += 4, d += 3)
            std::memcpy(d, s, 3);
    }
    auto append = [](void* ctx, void* data, int n) {
        auto* out = static_cast<std::vector<std::uint8_t>*>(ctx);
        const auto* b = static_cast<const std::uint8_t*>(data);
        out->insert(out->end(), b, b + n);
    };
    if (!stbi_write_jpg_to_func(append, &jpeg_, int(w), int(h), 3, rgb_.data(), kJpegQuality))
        jpeg_.clear();
    return jpeg_;
}

std::string writeImageAtomic(const std::string& path, const Image& img, ImageFormat format) {
    ImageEncoder encoder;
    const std::vector<std::uint8_t>& bytes = encoder.encode(img, format);
    if (bytes.empty()) return "cannot encode " + path + " as " + imageFormatName(format);
    return writeFileAtomic(path, bytes);
}

} // namespace slerpviz
