// The CSV writer shared by `slerpviz sample` and the window's export button.
#include "csv_export.hpp"

#include "core/measures.hpp"

#include <cstdio>
#include <sstream>

namespace slerpviz {

namespace {

void writeRow(std::ostringstream& out, double h, const char* method, const Quatd& q, double angle,
              double omega) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "%.9g,%s,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g\n", h, method, q.w,
                  q.x, q.y, q.z, angle, omega);
    out << buf;
}

} // namespace

std::string pairCsv(const Quatd& p, const Quatd& q, const std::vector<Method>& methods,
                    int steps, const InterpOptions& opt) {
    std::ostringstream csv;
    csv << "h,method,w,x,y,z,angle_from_p,omega\n";
    for (Method m : methods)
        for (const Sample& s : sampleMethod(m, p, q, steps, opt))
            writeRow(csv, s.h, methodName(m), s.q, s.angleFromP, s.omega);
    return csv.str();
}

std::string sequenceCsv(const SceneState& scene, const std::vector<Method>& methods, int steps,
                        const InterpOptions& opt) {
    // A sequence: time instead of h, angle from the first key, omega in rad/s.
    std::ostringstream csv;
    csv << "time,method,w,x,y,z,angle_from_first,omega\n";
    for (Method m : methods) {
        SequenceOptions so;
        so.method = m;
        so.kind = scene.sequenceKind;
        so.signAlign = scene.signAlign;
        so.interp = opt;
        const char* name = so.kind == SequenceMethod::Squad ? "squad" : methodName(m);
        for (const SequenceSample& s : sampleSequence(scene.sequence, so, steps))
            writeRow(csv, s.time, name, s.q, s.angleFromFirst, s.omega);
        if (so.kind == SequenceMethod::Squad) break; // one SQUAD curve whatever the methods
    }
    return csv.str();
}

std::string sceneCsv(const SceneState& scene, int steps) {
    const std::vector<Method> methods =
        scene.methods.empty() ? std::vector<Method>{Method::Slerp} : scene.methods;
    if (!scene.isTwoKey()) return sequenceCsv(scene, methods, steps, scene.interpOptions());
    return pairCsv(scene.p(), scene.q(), methods, steps, scene.interpOptions());
}

} // namespace slerpviz
