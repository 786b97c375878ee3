#include "frame_sequence.hpp"

#include "render/damage.hpp"

#include <glad/gl.h>

#include <algorithm>
#include <chrono>

namespace slerpviz {

namespace {

double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

} // namespace

void FrameSequence::renderInto(SceneState& scene, Image& img) {
    const int width = target_.width(), height = target_.height();
    const double t0 = now();
    FrameData f = buildFrame(scene, width, height);
    const double t1 = now();
    target_.bind();
    // The panels (made only when the scene shows them) are redrawn with the scene where either
    // changed since the previous frame.
    if (ui_) ui_->build(scene, width, height);
    const SceneOverlay panels{[&] { return ui_->changedSinceRendered(); }, [&](const PixelRect* r) { ui_->render(r); }};
    std::optional<std::vector<PixelRect>> changed = // since the previous frame; nullopt: anywhere
        renderer_.drawOver(drawn_ ? &*drawn_ : nullptr, f, ui_ ? &panels : nullptr);
    if (ui_) ui_->rendered();
    if (changed) {
        long long area = 0;
        for (const PixelRect& r : *changed) area += r.area();
        ++phases_.partialFrames;
        phases_.partialShare += std::min(1.0, double(area) / (double(width) * double(height)));
    }
    drawn_ = std::move(f);
    glFinish(); // so that draw time is not billed to the readback
    const double t2 = now();
    target_.resolve();
    glFinish();
    const double t3 = now();
    // Of a recycled image that holds an earlier frame, only what changed since.
    const long long index = frameCount_++;
    changes_.push_back(changed);
    if (changes_.size() > kKeptChanges) {
        changes_.pop_front();
        ++firstChange_;
    }
    std::optional<std::vector<PixelRect>> since;
    if (img.sequenceFrame >= 0 && img.sequenceFrame < index && img.sequenceFrame + 1 >= firstChange_) {
        std::vector<PixelRect> all;
        bool known = true;
        for (long long k = img.sequenceFrame + 1; k <= index && known; ++k) {
            const auto& c = changes_[size_t(k - firstChange_)];
            if (c) all.insert(all.end(), c->begin(), c->end());
            else known = false;
        }
        if (known) since = mergedDamage(all, width, height);
    }
    target_.readRawInto(img, since ? &*since : nullptr);
    img.sequenceFrame = index;
    img.changedSincePrevious = std::move(changed);
    phases_.build += t1 - t0;
    phases_.draw += t2 - t1;
    phases_.resolve += t3 - t2;
    phases_.read += now() - t3;
    ++phases_.frames;
}

} // namespace slerpviz
