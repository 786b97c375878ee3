// Image files in the formats a rendered frame is written as: PNG (the project's own encoder,
// png.hpp) and JPEG (stb_image_write's baseline encoder, quality kJpegQuality). Either way the
// file is written atomically (writeFileAtomic).
#pragma once

#include "render/image.hpp"
#include "png.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace slerpviz {

enum class ImageFormat { Png, Jpeg };

// 90: what image tools commonly take for a picture meant to look untouched; the default lesson at
// 1280x720 is then 163 KB, against 254 KB as PNG (thin lines and text keep JPEG's files large).
inline constexpr int kJpegQuality = 90;

const char* imageFormatName(ImageFormat f); // "PNG", "JPEG"

// Encodes images in either format; keeps its buffers from one image to the next (and the PNG
// encoder's reuse of the frame before, see PngEncoder). Not thread-safe: one per thread.
class ImageEncoder {
public:
    // The file's bytes, valid until the next encode(); empty when the image is unusable.
    const std::vector<std::uint8_t>& encode(const Image& img, ImageFormat format);

private:
    PngEncoder png_;
    std::vector<std::uint8_t> rgb_, jpeg_;
};

// Returns an error message ("cannot write /x/y.jpg: No such file or directory"), empty on success.
std::string writeImageAtomic(const std::string& path, const Image& img, ImageFormat format);

} // namespace slerpviz
