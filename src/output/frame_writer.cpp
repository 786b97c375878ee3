// FrameWriter: a bounded queue, N threads each with its own ImageEncoder.
#include "frame_writer.hpp"

#include "image_file.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <new>

namespace slerpviz {
namespace {

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

} // namespace

int defaultEncodeThreads() {
    const int cores = int(std::thread::hardware_concurrency());
    return std::max(1, cores - 1);
}

FrameWriter::FrameWriter(int threads, ImageFormat format)
    : capacity_(size_t(std::max(1, threads)) + 1), format_(format), oneEncoder_(threads <= 1) {
    for (int i = 0; i < std::max(1, threads); ++i) threads_.emplace_back([this] { work(); });
}

FrameWriter::~FrameWriter() {
    finish();
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    changed_.notify_all();
    for (std::thread& t : threads_) t.join();
}

Image FrameWriter::takeImage() {
    std::lock_guard lock(mutex_);
    if (spare_.empty()) return {};
    Image img = std::move(spare_.back());
    spare_.pop_back();
    return img;
}

bool FrameWriter::submit(int index, std::string path, Image img) {
    std::unique_lock lock(mutex_);
    const double t0 = now();
    changed_.wait(lock, [&] { return errorIndex_ >= 0 || queue_.size() + busy_ < capacity_; });
    waitSec_ += now() - t0;
    if (errorIndex_ >= 0) return false;
    queue_.push_back({index, std::move(path), std::move(img)});
    lock.unlock();
    changed_.notify_all();
    return true;
}

std::string FrameWriter::finish() {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return queue_.empty() && busy_ == 0; });
    return error_;
}

void FrameWriter::work() {
    ImageEncoder encoder;
    std::unique_lock lock(mutex_);
    for (;;) {
        changed_.wait(lock, [&] { return stop_ || !queue_.empty(); });
        if (queue_.empty()) return; // stop_
        Job job = std::move(queue_.front());
        queue_.pop_front();
        if (errorIndex_ >= 0 && job.index > errorIndex_) { // after a failure: drop, do not write
            spare_.push_back(std::move(job.img));
            changed_.notify_all();
            continue;
        }
        ++busy_;
        lock.unlock();
        // What changed since the frame before is of use only to the encoder that encoded it.
        if (!oneEncoder_) job.img.changedSincePrevious.reset();
        std::string err;
        bool oom = false;
        double encodeSec = 0, writeSec = 0;
        try {
            const double t0 = now();
            const std::vector<std::uint8_t>& bytes = encoder.encode(job.img, format_);
            const double t1 = now();
            encodeSec = t1 - t0;
            err = bytes.empty() ? "cannot encode " + job.path + " as " + imageFormatName(format_)
                                : writeFileAtomic(job.path, bytes);
            writeSec = now() - t1;
        } catch (const std::bad_alloc&) {
            err = "out of memory while encoding " + job.path;
            oom = true;
        } catch (const std::exception& e) {
            err = "cannot write " + job.path + ": " + e.what();
        }
        lock.lock();
        --busy_;
        encodeSec_ += encodeSec;
        writeSec_ += writeSec;
        if (!err.empty() && (errorIndex_ < 0 || job.index < errorIndex_)) {
            errorIndex_ = job.index;
            error_ = err;
            outOfMemory_ = oom;
        }
        spare_.push_back(std::move(job.img));
        changed_.notify_all();
    }
}

} // namespace slerpviz
