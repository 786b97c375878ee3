// libFuzzer target: the rotation text parser. Whatever the text, parseRotation must either fail
// with a message or return a finite unit quaternion; never crash, never NaN.
#include "core/rotation.hpp"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const slerpviz::ParsedRotation r = slerpviz::parseRotation(text);
    if (r.ok) {
        if (!slerpviz::isFinite(r.q) || std::abs(slerpviz::norm4(r.q) - 1.0) > 1e-9) std::abort();
    } else if (r.error.empty()) {
        std::abort();
    }
    return 0;
}
