// The PNG or JPEG frames of a sequence encoded and written on worker threads while the caller draws
// the next frame. Memory stays bounded: at most threads + 1 frames wait or are being encoded, and
// their images are recycled (takeImage) so that a long sequence reuses the same few buffers.
// With one thread, frames reach its encoder in order, and what an Image says changed since the
// frame before (changedSincePrevious) lets it redo only that; with more, they encode whole.
#pragma once

#include "image_file.hpp"
#include "render/image.hpp"

#include <condition_variable>
#include <deque>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace slerpviz {

class FrameWriter {
public:
    // threads: encoding threads, at least 1; every frame is written in `format`.
    explicit FrameWriter(int threads, ImageFormat format = ImageFormat::Png);
    ~FrameWriter(); // finish(), then joins
    FrameWriter(const FrameWriter&) = delete;
    FrameWriter& operator=(const FrameWriter&) = delete;

    // An image to read the next frame into: one whose frame has been written (storage kept), or
    // an empty one.
    Image takeImage();
    // Queues frame `index` for writing to `path` (atomically). Blocks while the queue is
    // full. Returns false once some frame has failed: the caller should stop drawing.
    bool submit(int index, std::string path, Image img);
    // Waits until every queued frame is written (frames queued after a failure are dropped).
    // Returns the error of the lowest-numbered frame that failed; empty when all were written.
    std::string finish();

    // True when the failure reported by finish() was running out of memory (exit 70, not 73).
    bool outOfMemory() const { return outOfMemory_; }

    // Seconds summed over the threads: encoding, writing files; and the caller's wait in submit().
    double encodeSeconds() const { return encodeSec_; }
    double writeSeconds() const { return writeSec_; }
    double waitSeconds() const { return waitSec_; }

private:
    struct Job {
        int index;
        std::string path;
        Image img;
    };
    void work();

    size_t capacity_;
    ImageFormat format_;
    bool oneEncoder_; // frames reach one encoder in order: it may reuse the previous one's work
    std::mutex mutex_;
    std::condition_variable changed_;
    std::deque<Job> queue_;
    std::vector<Image> spare_;
    size_t busy_ = 0;
    bool stop_ = false;
    int errorIndex_ = -1;
    bool outOfMemory_ = false;
    std::string error_;
    double encodeSec_ = 0, writeSec_ = 0, waitSec_ = 0;
    std::vector<std::thread> threads_;
};

// Encoding threads for a sequence on this machine: the cores less one (the drawing thread and
// the GL driver's own threads need it), at least 1.
int defaultEncodeThreads();

} // namespace slerpviz
