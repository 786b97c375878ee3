// The frames of a sequence drawn into one offscreen target, each redrawing only where it differs
// from the frame before (Renderer::drawOver, with the panels when there are any) and read back
// into a recycled image only where that image is out of date. What `slerpviz render --frames`
// and the soak test run; a single image is a sequence of one.
#pragma once

#include "imgui_overlay.hpp"
#include "render/offscreen.hpp"

#include "render/frame.hpp"
#include "render/renderer.hpp"

#include <deque>
#include <optional>
#include <vector>

namespace slerpviz {

class FrameSequence {
public:
    // ui may be null (no panels). All three outlive the sequence.
    FrameSequence(Renderer& renderer, OffscreenTarget& target, HeadlessUi* ui)
        : renderer_(renderer), target_(target), ui_(ui) {}

    // Seconds spent in each phase, summed over the frames (SLERPVIZ_TIMING), and how many frames
    // were redrawn only in part, with the share of their pixels that was redrawn (the rectangles'
    // areas over the frame's, summed over those frames; a test's proof that drawOver took its
    // partial path).
    struct Phases {
        double build = 0, draw = 0, resolve = 0, read = 0;
        int frames = 0, partialFrames = 0;
        double partialShare = 0;
    };

    // Draws the scene at its current h and reads it into img (GL's rows: bottomUp), whose storage
    // is reused; an img that holds an earlier frame of this sequence is only brought up to date.
    void renderInto(SceneState& scene, Image& img);
    // The next frame is drawn whole (the renderer's model was replaced: nothing to compare).
    void forgetDrawn() { drawn_.reset(); }
    const Phases& phases() const { return phases_; }

private:
    Renderer& renderer_;
    OffscreenTarget& target_;
    HeadlessUi* ui_;
    std::optional<FrameData> drawn_; // what the target holds (under the panels)
    // Where each of the last frames differed from the one before (nullopt: anywhere): frame
    // firstChange_ + i at [i]. The partial readback it allows pays for this history: reading
    // every frame whole made `render --no-ui --size 1920x1080 --frames 60` 1.14-1.15x as long
    // (paired whole-process runs, medians of 7, A/B wall 0.867 and 0.878; CPU 0.93x: the
    // readback is memory-bound, ~0.7 ms of CPU and 3-6 ms of wall a frame on a loaded 2-core
    // machine, of ~18 ms). Only the last kKeptChanges are kept (an image older than that is
    // read back whole), so that a sequence of 10^5 frames does not keep 10^5 lists.
    static constexpr size_t kKeptChanges = 64;
    std::deque<std::optional<std::vector<PixelRect>>> changes_;
    long long firstChange_ = 0, frameCount_ = 0;
    Phases phases_;
};

} // namespace slerpviz
