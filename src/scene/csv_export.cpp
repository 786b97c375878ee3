// The CSV writer shared by `slerpviz sample` and the window's export button.
#include "csv_export.hpp"
#include "scene_io.hpp"

#include "core/measures.hpp"

#include <cstdio>

namespace slerpviz {

namespace {

// Rows are gathered into pieces of about this size before they go to the sink.
constexpr size_t kPieceBytes = 1 << 16;

class RowWriter {
public:
    explicit RowWriter(const CsvSink& sink) : sink_(sink) { piece_.reserve(kPieceBytes + 256); }
    bool text(std::string_view t) {
        piece_ += t;
        return piece_.size() < kPieceBytes || flush();
    }
    bool row(double h, const char* method, const Quatd& q, double angle, double omega) {
        char buf[256];
        const int n = std::snprintf(buf, sizeof buf, "%.9g,%s,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g\n", h,
                                    method, q.w, q.x, q.y, q.z, angle, omega);
        return text(std::string_view(buf, size_t(n)));
    }
    bool flush() {
        const bool ok = ok_ && (piece_.empty() || sink_(piece_));
        piece_.clear();
        ok_ = ok;
        return ok;
    }

private:
    const CsvSink& sink_;
    std::string piece_;
    bool ok_ = true;
};

} // namespace

bool writePairCsv(const CsvSink& sink, const Quatd& p, const Quatd& q,
                  const std::vector<Method>& methods, int steps, const InterpOptions& opt) {
    RowWriter out(sink);
    if (!out.text("h,method,w,x,y,z,angle_from_p,omega\n")) return false;
    for (Method m : methods)
        for (const Sample& s : sampleMethod(m, p, q, steps, opt))
            if (!out.row(s.h, methodName(m), s.q, s.angleFromP, s.omega)) return false;
    return out.flush();
}

bool writeSequenceCsv(const CsvSink& sink, const SceneState& scene,
                      const std::vector<Method>& methods, int steps, const InterpOptions& opt) {
    // A sequence: time instead of h, angle from the first key, omega in rad/s.
    RowWriter out(sink);
    if (!out.text("time,method,w,x,y,z,angle_from_first,omega\n")) return false;
    for (Method m : methods) {
        SequenceOptions so;
        so.method = m;
        so.kind = scene.sequenceKind;
        so.signAlign = scene.signAlign;
        so.interp = opt;
        const char* name = so.kind == SequenceMethod::Squad ? "squad" : methodName(m);
        for (const SequenceSample& s : sampleSequence(scene.sequence, so, steps))
            if (!out.row(s.time, name, s.q, s.angleFromFirst, s.omega)) return false;
        if (so.kind == SequenceMethod::Squad) break; // one SQUAD curve whatever the methods
    }
    return out.flush();
}

bool writeSceneCsv(const CsvSink& sink, const SceneState& scene, int steps) {
    const std::vector<Method> methods =
        scene.methods.empty() ? std::vector<Method>{Method::Slerp} : scene.methods;
    if (!scene.isTwoKey()) return writeSequenceCsv(sink, scene, methods, steps, scene.interpOptions());
    return writePairCsv(sink, scene.p(), scene.q(), methods, steps, scene.interpOptions());
}

bool writeSavedSceneCsv(const CsvSink& sink, const SceneState& scene, int steps) {
    const SceneLoad saved = parseScene(sceneToJson(scene));
    return writeSceneCsv(sink, saved.ok ? saved.state : scene, steps);
}

namespace {

CsvSink into(std::string& s) {
    return [&s](std::string_view piece) {
        s += piece;
        return true;
    };
}

} // namespace

std::string pairCsv(const Quatd& p, const Quatd& q, const std::vector<Method>& methods,
                    int steps, const InterpOptions& opt) {
    std::string csv;
    writePairCsv(into(csv), p, q, methods, steps, opt);
    return csv;
}

std::string sequenceCsv(const SceneState& scene, const std::vector<Method>& methods, int steps,
                        const InterpOptions& opt) {
    std::string csv;
    writeSequenceCsv(into(csv), scene, methods, steps, opt);
    return csv;
}

std::string sceneCsv(const SceneState& scene, int steps) {
    std::string csv;
    writeSceneCsv(into(csv), scene, steps);
    return csv;
}

} // namespace slerpviz
