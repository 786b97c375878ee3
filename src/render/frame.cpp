// buildFrame(): SceneState -> FrameData: the scene (the object, the sphere, the traces, the keys'
// tips and ghosts, the strip), the slide's band, the graph and the component curves; the S^3 view
// is s3_view.cpp's. No GL here.
#include "frame.hpp"

#include "core/measures.hpp"
#include "core/sequence.hpp"
#include "frame_detail.hpp"
#include "palette.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdio>
#include <optional>

namespace slerpviz {

namespace frame_detail {

std::vector<double> hValues(double h0, double h1, int steps) {
    std::vector<double> v(size_t(steps) + 1);
    for (int i = 0; i <= steps; ++i)
        v[size_t(i)] = h0 + (h1 - h0) * double(i) / double(steps);
    return v;
}

std::vector<double> traceHValues(const SceneState& s, int heightPx) {
    double h0 = 0, h1 = 1;
    hRange(s, h0, h1);
    const size_t byPixels =
        std::max<size_t>(kTraceSteps, size_t(std::ceil(kSamplesPerPx * M_PI * double(heightPx))));
    const size_t steps = std::min(
        {size_t(kTraceSteps) * (s.sequence.keys.size() - 1), size_t(kMaxTraceSteps), byPixels});
    return hValues(h0, h1, int(steps));
}

int plotSampleBudget(float widthPx) {
    return std::max(kGraphSteps, int(std::ceil(kSamplesPerPx * std::max(widthPx, 0.0f))));
}

TickSpan tickSpan(const SceneState& s) {
    if (s.isTwoKey()) return {0.0, 1.0};
    TickSpan span;
    hRange(s, span.h0, span.h1);
    return span;
}

std::vector<double> tickHValues(const SceneState& s) {
    if (s.ticks <= 0) return {}; // no tick marks
    const TickSpan span = tickSpan(s);
    return hValues(span.h0, span.h1, std::min(s.ticks, kMaxTicks));
}

std::optional<SceneState> referenceScene(const SceneState& s, const char** name) {
    if (isSquad(s)) {
        SceneState pw = s;
        pw.sequenceKind = SequenceMethod::Piecewise;
        if (name) *name = "piecewise SLERP";
        return pw;
    }
    if (s.isTwoKey() && dot4(s.p(), s.q()) < 0.0) {
        SceneState other = s;
        other.path = s.path == Path::Shortest ? Path::AsGiven : Path::Shortest;
        if (name)
            *name = other.path == Path::AsGiven ? "SLERP, long way (q)" : "SLERP, short way (-q)";
        return other;
    }
    return std::nullopt;
}

glm::vec4 curveColor(const SceneState& s, Method m) {
    return isSquad(s) ? squadColor(s.theme) : methodColor(m, s.theme);
}

std::vector<Polyline> sphereGridLines(const ThemePalette& pal, float pxScale) {
    std::vector<Polyline> out;
    const glm::vec4 grid = pal.sphereGrid;
    const glm::vec4 equator = pal.sphereEquator;
    const float w = 1.0f * pxScale;
    constexpr int kSeg = 96;
    constexpr float kPi = 3.14159265358979f;
    for (int lat = -60; lat <= 60; lat += 30) {
        Polyline l;
        l.color = lat == 0 ? equator : grid;
        l.widthPx = w;
        l.backFade = 0.45f;
        const float z = std::sin(float(lat) * kPi / 180.0f),
                    r = std::cos(float(lat) * kPi / 180.0f);
        for (int i = 0; i <= kSeg; ++i) {
            const float a = 2.0f * kPi * float(i) / kSeg;
            l.points.push_back({r * std::cos(a), r * std::sin(a), z});
        }
        out.push_back(std::move(l));
    }
    for (int lon = 0; lon < 180; lon += 30) {
        Polyline l;
        l.color = grid;
        l.widthPx = w;
        l.backFade = 0.45f;
        const float a = float(lon) * kPi / 180.0f;
        for (int i = 0; i <= kSeg; ++i) {
            const float t = 2.0f * kPi * float(i) / kSeg;
            l.points.push_back({std::cos(t) * std::cos(a), std::cos(t) * std::sin(a), std::sin(t)});
        }
        out.push_back(std::move(l));
    }
    return out;
}

} // namespace frame_detail

using namespace frame_detail;

namespace {

Quatd normalisedOrIdentity(const Quatd& q) {
    const double n = norm4(q);
    if (!(n > 1e-300) || !std::isfinite(n)) return Quatd(1, 0, 0, 0);
    return Quatd(q.w / n, q.x / n, q.y / n, q.z / n);
}

// The x axis never gets more labels than this (a sequence's nice step gives at most ~6).
constexpr int kMaxAxisLabels = 64;

// 1, 2, 2.5, 5 times a power of ten, at least v.
double niceCeil(double v) {
    if (!(v > 0.0) || !std::isfinite(v)) return 1.0;
    const double p = std::pow(10.0, std::floor(std::log10(v)));
    for (double m : {1.0, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0}) { // fifths stay readable
        if (m * p >= v * (1.0 - 1e-12)) return m * p;
    }
    return 10.0 * p;
}

std::string formatNumber(double v, double step) {
    char buf[32];
    // As many decimals as the step needs (0.25 -> 2: "0.25", not a rounded "0.3"), at most 3.
    int decimals = 0;
    while (decimals < 3 && std::abs(step * std::pow(10.0, decimals) -
                                    std::round(step * std::pow(10.0, decimals))) > 1e-6)
        ++decimals;
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    return buf;
}

// Curve samples of one method: h (or time) and omega in rad per unit h (or rad/s).
struct Curve {
    std::vector<double> x, omega, closedForm; // closedForm empty when the method has none
};

// Seconds per unit h on a graph's x axis: the duration for two keys that have one, else 1 (h,
// or a sequence's times, already seconds).
double xScaleOf(const SceneState& s) {
    return (s.isTwoKey() && s.durationSec > 0.0) ? s.durationSec : 1.0;
}

// Legend text: short, so it never runs into the curves ("form 5", not the whole formula, which
// the panels spell out).
std::string curveLabel(const SceneState& s, Method m) {
    if (isSquad(s)) return "SQUAD";
    const std::string label = shortMethodLabel(m);
    return s.isTwoKey() ? label : label + " piecewise";
}

// Where method m's q(h) puts the traced body axis: q v q*, the rotation applied to v. For a unit
// q that is the rotated axis on the unit sphere; raw LERP's q is not unit, and q v q* has length
// |q|^2, so its trace is the chord that cuts inside the sphere (radius cos^2(Omega/2) at h = 1/2)
// while pointing where NLERP's does: the lesson's "LERP leaves the sphere", in three dimensions.
glm::vec3 axisTip(const PreparedOrientation& at, Method m, double h, const Vec3d& axis) {
    const Quatd q = at.at(h);
    const double scale = m == Method::Lerp ? dot4(q, q) : 1.0;
    return toVec3f(rotateVector(q, axis) * scale);
}

MethodTrace buildTrace(const SceneState& s, Method m, const Vec3d& axis, int heightPx) {
    MethodTrace t;
    t.method = m;
    t.color = curveColor(s, m);
    const PreparedOrientation at(s, m); // once: a trace has kTraceSteps points per segment
    for (double h : traceHValues(s, heightPx))
        t.path.push_back(axisTip(at, m, h, axis));
    for (double h : tickHValues(s)) {
        t.tickH.push_back(h);
        t.ticks.push_back(axisTip(at, m, h, axis));
    }
    t.current = axisTip(at, m, s.h, axis);
    return t;
}

// The progress of a method at q(h) (two keys): the S^3 angle from p to q(h), normalised, as a
// share of the angle from p to q' (the method's own end); SLERP's is h itself.
double progressShare(const SceneState& s, const Quatd& qh) {
    const double whole = quatAngle(s.p(), alignForPath(s.p(), s.q(), s.path));
    return whole > 1e-12 ? quatAngle(s.p(), normalisedOrIdentity(qh)) / whole : 0.0;
}

Curve buildProgressCurve(const SceneState& s, Method m, double h0, double h1) {
    Curve c;
    for (const Sample& smp :
         sampleMethod(m, s.p(), s.q(), kGraphSteps, s.interpOptions(), h0, h1)) {
        c.x.push_back(smp.h);
        c.omega.push_back(progressShare(s, smp.q));
    }
    if (m == Method::Slerp) c.closedForm = c.x; // the closed form: h itself
    return c;
}

// samples: the plot's budget (plotSampleBudget); a sequence with more segments than that is
// sampled evenly, each sample from the right (its keys are then closer than a pixel).
Curve buildCurve(const SceneState& s, Method m, double h0, double h1, int samples) {
    Curve c;
    if (s.isTwoKey()) {
        for (const Sample& smp :
             sampleMethod(m, s.p(), s.q(), kGraphSteps, s.interpOptions(), h0, h1)) {
            c.x.push_back(smp.h);
            c.omega.push_back(smp.omega);
        }
        if (speedClosedForm(m, s.p(), s.q(), 0.5, s.interpOptions())) {
            for (double h : c.x)
                c.closedForm.push_back(
                    speedClosedForm(m, s.p(), s.q(), h, s.interpOptions()).value_or(0.0));
        }
    } else {
        // Segment by segment, each end taken from its own side (sequenceSpeed one-sided), so that
        // two points share a key's time: a jump of omega there is drawn as a vertical step, not
        // as a slope over one sample. About kGraphSteps samples in all, at least 8 a segment.
        const PreparedSequence seq(s.sequence, sequenceOptions(s, m)); // once for all samples
        const auto& keys = s.sequence.keys;
        const double span = s.tMax() - s.tMin();
        if (keys.size() - 1 > size_t(samples) / 2) {
            for (double t : hValues(s.tMin(), s.tMax(), samples)) {
                c.x.push_back(t);
                c.omega.push_back(seq.speed(t, t < s.tMax() ? +1 : -1));
            }
            return c;
        }
        for (size_t i = 0; i + 1 < keys.size(); ++i) {
            const double a = keys[i].time, b = keys[i + 1].time;
            // At least 8 a segment, but 1 when there are thousands (the graph stays ~linear).
            const int least = keys.size() > 1024 ? 1 : 8;
            const int n = std::max(least, int(std::lround(kGraphSteps * (b - a) / span)));
            for (int j = 0; j <= n; ++j) {
                const double t = j == n ? b : a + (b - a) * double(j) / double(n);
                c.x.push_back(t);
                c.omega.push_back(seq.speed(t, j == n ? -1 : +1));
            }
        }
    }
    return c;
}

void addAxisTriad(FrameData& f, const glm::quat& q, Theme theme) {
    for (int a = 0; a < 3; ++a) {
        glm::vec3 e(0.0f);
        e[a] = 1.0f;
        Polyline l;
        l.color = axisColor(a, theme);
        l.widthPx = 3.0f * f.pxScale;
        l.points = {glm::vec3(0.0f), q * e};
        f.axes.push_back(std::move(l));
    }
}

// The translucent panel with the plot box on it, as rectangles that do not overlap, so that each
// pixel is blended once (a software rasteriser pays for every blended pixel): four strips of
// the panel around the box, and the box in the colour of its fill over the panel's, which the
// "over" operator composes into one: alpha A = a + b(1 - a), colour (a c_a + b(1 - a) c_b) / A.
void addPanelFills(Overlay2D& o, const RectPx& panel, const glm::vec4& panelColor,
                   const RectPx& box, const glm::vec4& boxColor) {
    const float a = boxColor.a, b = panelColor.a * (1.0f - a), alpha = a + b;
    const glm::vec3 rgb = alpha > 0.0f
                              ? (a * glm::vec3(boxColor) + b * glm::vec3(panelColor)) / alpha
                              : glm::vec3(0.0f);
    o.rects.push_back({{panel.x0, panel.y0, panel.x1, box.y0}, panelColor}); // above the box
    o.rects.push_back({{panel.x0, box.y1, panel.x1, panel.y1}, panelColor}); // below
    o.rects.push_back({{panel.x0, box.y0, box.x0, box.y1}, panelColor});     // left
    o.rects.push_back({{box.x1, box.y0, panel.x1, box.y1}, panelColor});     // right
    o.rects.push_back({box, glm::vec4(rgb, alpha)});
}

// The plot box inside a graph panel and its x range: h, or seconds when h runs over a duration
// (two keys) or for sequences (key times). Returns whether x is in seconds.
bool placePlot(GraphLayout& g, const SceneState& s, const RectPx& panel, float font) {
    g.panel = panel;
    g.plot = {panel.x0 + 3.4f * font, panel.y0 + 2.1f * font, panel.x1 - 1.0f * font,
              panel.y1 - 2.4f * font};
    double h0 = 0, h1 = 1;
    hRange(s, h0, h1);
    const double xScale = xScaleOf(s);
    g.xMin = h0 * xScale;
    g.xMax = h1 * xScale;
    return !s.isTwoKey() || s.durationSec > 0.0;
}

// The x axis under a plot: quarters of h; for sequences (any key times) a nice step of at most
// a fifth, so that the labels stay short. Labels ("0.25", "12.5") need ~3 em between their
// centres: fewer, coarser steps where the plot is narrow. With a grid colour, a vertical line
// at each step.
void addXAxis(Overlay2D& o, const GraphLayout& g, const SceneState& s, bool seconds, float font,
              float small, const ThemePalette& pal, const glm::vec4* grid, float pxScale) {
    const RectPx& p = g.plot;
    auto xPx = [&](double x) { return float(p.x0 + (x - g.xMin) / (g.xMax - g.xMin) * p.width()); };
    const bool roomy = p.width() >= 4.0f * 3.0f * small;
    const double xStep = s.isTwoKey() ? (g.xMax - g.xMin) / (roomy ? 4.0 : 2.0)
                                      : niceCeil((g.xMax - g.xMin) / (roomy ? 5.0 : 2.5));
    // Integer steps: no "-0.0" from ceil(-tiny), no drift from adding up.
    // At most kMaxAxisLabels whatever the numbers (a degenerate range must not loop forever).
    const double firstK = std::ceil(g.xMin / xStep - 1e-9);
    const bool xLabelsOk = std::isfinite(firstK) && std::isfinite(g.xMax / xStep) && xStep > 0.0 &&
                           g.xMax / xStep - firstK < double(kMaxAxisLabels);
    const long firstStep = xLabelsOk ? std::lround(firstK) : 0;
    for (long k = firstStep; xLabelsOk && double(k) * xStep <= g.xMax + 1e-9 * xStep; ++k) {
        const double x = double(k) * xStep;
        if (grid)
            o.lines.push_back({{glm::vec3(xPx(x), p.y1, 0.0f), glm::vec3(xPx(x), p.y0, 0.0f)},
                               *grid,
                               1.0f * pxScale});
        o.texts.push_back({formatNumber(x, xStep),
                           {xPx(x), p.y1 + 0.75f * font},
                           pal.dimText,
                           small,
                           TextAlign::Center});
    }
    o.texts.push_back({seconds ? "t [s]" : "h",
                       {0.5f * (p.x0 + p.x1), p.y1 + 1.75f * font},
                       pal.text,
                       font,
                       TextAlign::Center});
}

// One graph panel's plot as it is built: its text sizes, its curves, and where a value lands in
// pixels. The steps below (addGraph) each add one part of the plot to the overlay.
struct Plot {
    const SceneState& s;
    const ThemePalette& pal;
    GraphLayout& g;
    float font = 0, small = 0, pxScale = 1;
    // The legend's row pitch and text (legendFit): the font and small, or less where its rows
    // would pass the headroom plotTop keeps above the curves, or a name the plot's width.
    float legendFont = 0, legendSmall = 0, legendColumnW = 0;
    int legendPerColumn = 1;
    bool progress = false; // the progress (two keys), else omega
    double xScale = 1, yScale = 1;
    std::vector<Method> shown{};
    std::vector<Curve> curves{};
    // The reference drawn dashed beside the curves (referenceScene): piecewise SLERP under
    // SQUAD, or SLERP the other way round for q vs -q.
    std::optional<Curve> reference{};
    const char* referenceName = nullptr;
    bool anyClosedForm = false;

    glm::vec3 toPx(double x, double y) const {
        const RectPx& p = g.plot;
        const double tx = (x - g.xMin) / (g.xMax - g.xMin);
        const double ty = std::clamp(y / g.yMax, -0.02, 1.02);
        return glm::vec3(float(p.x0 + tx * p.width()), float(p.y1 - ty * p.height()), 0.0f);
    }
    // A curve's x (h, or key times) on the axis: seconds for two keys with a duration.
    double curveX(double x) const { return x * (s.isTwoKey() ? xScale : 1.0); }
};

// The shown methods' curves over [h0, h1] and the reference's; returns the largest value, in
// the plot's unit.
double buildPlotCurves(Plot& pl, double h0, double h1) {
    const SceneState& s = pl.s;
    double maxOmega = 0.0;
    auto grow = [&](const Curve& c) {
        for (double w : c.omega)
            if (std::isfinite(w)) maxOmega = std::max(maxOmega, w * pl.yScale);
        for (double w : c.closedForm)
            if (std::isfinite(w)) maxOmega = std::max(maxOmega, w * pl.yScale);
    };
    const int samples = plotSampleBudget(pl.g.plot.width());
    for (Method m : pl.shown) {
        pl.curves.push_back(pl.progress ? buildProgressCurve(s, m, h0, h1)
                                        : buildCurve(s, m, h0, h1, samples));
        grow(pl.curves.back());
    }
    if (const std::optional<SceneState> ref =
            pl.progress ? std::nullopt : referenceScene(s, &pl.referenceName)) {
        pl.reference = buildCurve(*ref, Method::Slerp, h0, h1, samples);
        grow(*pl.reference);
    }
    pl.anyClosedForm = std::any_of(pl.curves.begin(), pl.curves.end(),
                                   [](const Curve& c) { return !c.closedForm.empty(); });
    return maxOmega;
}

// One row of a legend: its text and its sample line (solid or dashed).
struct LegendEntry {
    std::string text;
    glm::vec4 textColor, sampleColor;
    float sampleWidth;
    bool dashedSample;
};

// The plot's legend rows: the methods, the reference (the speed plot), the closed form.
std::vector<LegendEntry> legendEntries(const Plot& pl) {
    std::vector<LegendEntry> out;
    for (Method m : pl.shown)
        out.push_back({curveLabel(pl.s, m), pl.pal.text, curveColor(pl.s, m), 2.5f * pl.pxScale, false});
    if (pl.reference && !pl.progress)
        out.push_back({pl.referenceName, pl.pal.dimText,
                       towardsWhite(methodColor(Method::Slerp, pl.s.theme), 0.25f), 1.5f * pl.pxScale, true});
    if (pl.anyClosedForm)
        out.push_back({pl.progress ? "SLERP's: h itself" : "closed form", pl.pal.dimText, pl.pal.legendLine,
                       1.3f * pl.pxScale, true});
    return out;
}

// The legend's font and columns: at the plot's font in as few columns as its rows (0.9 font to
// the first, 1.25 font apart) fit in half the plot's height, the headroom plotTop keeps above
// the curves, and the columns its width; where no count of columns fits, the font shrinks to the
// count that fits largest. So a legend never covers a curve nor leaves its plot.
void legendFit(Plot& pl) {
    const std::vector<LegendEntry> entries = legendEntries(pl);
    const int n = std::max(1, int(entries.size()));
    float widest = 0.0f; // at a font of 1 px: the text at small, its sample and a gap
    for (const LegendEntry& e : entries)
        widest = std::max(widest, bandTextWidthPx(e.text, 13.0f / 15.0f));
    const float columnEm = widest + 2.2f + 1.0f;
    float best = -1.0f;
    for (int cols = 1; cols <= n; ++cols) {
        const int perColumn = (n + cols - 1) / cols;
        const float byHeight = 0.5f * pl.g.plot.height() / (0.9f + 1.25f * float(perColumn) + 0.4f);
        const float byWidth = pl.g.plot.width() / (float(cols) * columnEm + 0.5f);
        const float font = std::max(0.0f, std::min({pl.font, byHeight, byWidth}));
        if (font > best + 1e-4f) {
            best = font;
            pl.legendPerColumn = perColumn;
        }
        if (font >= pl.font) break; // full size: the fewest columns
    }
    pl.legendFont = best;
    pl.legendSmall = best * (13.0f / 15.0f);
    pl.legendColumnW = columnEm * best;
}

// The y axis's top. Headroom: the legend sits in the plot's top-right corner, so the curves are
// kept below its last row (rows of 1.25 font from 0.9 font down; capped so a long legend cannot
// flatten the curves to nothing: at most half the plot, reached at large UI scales), then
// rounded up to a nice scale. Progress: the legend goes top-left, where curves from (0, 0) to
// (1, 1) are not; past 1 only when extrapolating.
double plotTop(const Plot& pl, double maxOmega) {
    if (pl.progress) return maxOmega <= 1.0 + 1e-9 ? 1.0 : niceCeil(maxOmega);
    const double legendFrac = std::min(0.5, (0.9 + 1.25 * pl.legendPerColumn) * double(pl.legendFont) /
                                                std::max(1.0, double(pl.g.plot.height())));
    return niceCeil(maxOmega * 1.04 / (1.0 - legendFrac));
}

// y grid and labels: 5 steps of a nice size.
void addYAxis(Overlay2D& o, const Plot& pl) {
    const GraphLayout& g = pl.g;
    const double yStep = g.yMax / 5.0;
    for (int i = 0; i <= 5; ++i) {
        const double y = yStep * i;
        o.lines.push_back(
            {{pl.toPx(g.xMin, y), pl.toPx(g.xMax, y)}, pl.pal.graphGrid, 1.0f * pl.pxScale});
        o.texts.push_back({formatNumber(y, yStep),
                           {g.plot.x0 - 0.4f * pl.font, pl.toPx(g.xMin, y).y},
                           pl.pal.dimText,
                           pl.small,
                           TextAlign::Right});
    }
}

// Sequences: a dashed vertical line at each key's time, its number above the plot.
void addKeyMarkers(Overlay2D& o, const Plot& pl) {
    const SceneState& s = pl.s;
    if (s.isTwoKey()) return;
    GraphLayout& g = pl.g;
    for (size_t i : decoratedKeys(s)) {
        const double kt = s.sequence.keys[i].time;
        g.keyMarkers.push_back(kt);
        const Polyline l{
            {pl.toPx(kt, 0.0), pl.toPx(kt, g.yMax)}, pl.pal.keyLine, 1.2f * pl.pxScale};
        for (Polyline& d : dashed(l, 5.0f * pl.pxScale, 3.0f * pl.pxScale))
            o.lines.push_back(std::move(d));
        o.texts.push_back({std::to_string(i + 1),
                           {pl.toPx(kt, 0).x, g.plot.y0 - 0.55f * pl.font},
                           pl.pal.text,
                           pl.small,
                           TextAlign::Center});
    }
}

void addGraphTitle(Overlay2D& o, const Plot& pl) {
    const char* progressTitle = pl.s.graphMode == GraphMode::Both
                                    ? "progress: angle done / whole"
                                    : "progress: angle from p / whole angle";
    o.texts.push_back({pl.progress ? std::string(progressTitle)
                                   : std::string("angular speed \xCF\x89  [") + pl.g.yUnit + "]",
                       {pl.g.panel.x0 + 0.7f * pl.font, pl.g.panel.y0 + 0.95f * pl.font},
                       pl.pal.text,
                       pl.font,
                       TextAlign::Left});
}

// The reference (dashed), then each curve: measured (solid), closed form (thin dashes, lighter)
// on top.
void addPlotCurves(Overlay2D& o, const Plot& pl) {
    const SceneState& s = pl.s;
    const float px = pl.pxScale;
    if (pl.reference) {
        Polyline ref{{}, towardsWhite(methodColor(Method::Slerp, s.theme), 0.25f), 1.5f * px};
        for (size_t i = 0; i < pl.reference->x.size(); ++i)
            ref.points.push_back(
                pl.toPx(pl.curveX(pl.reference->x[i]), pl.reference->omega[i] * pl.yScale));
        for (Polyline& d : dashed(ref, 6.0f * px, 4.0f * px))
            o.lines.push_back(std::move(d));
    }
    for (size_t k = 0; k < pl.curves.size(); ++k) {
        const Curve& curve = pl.curves[k];
        const glm::vec4 c = curveColor(s, pl.shown[k]);
        Polyline measured{{}, c, 2.2f * px};
        for (size_t i = 0; i < curve.x.size(); ++i)
            measured.points.push_back(pl.toPx(pl.curveX(curve.x[i]), curve.omega[i] * pl.yScale));
        o.lines.push_back(measured);
        if (curve.closedForm.empty()) continue;
        Polyline cf{{}, towardsWhite(c, 0.45f), 1.3f * px};
        for (size_t i = 0; i < curve.x.size(); ++i)
            cf.points.push_back(pl.toPx(curve.x[i] * pl.xScale, curve.closedForm[i] * pl.yScale));
        for (Polyline& d : dashed(cf, 6.0f * px, 4.0f * px))
            o.lines.push_back(std::move(d));
    }
}

// The cursor at the current h, with a dot on each curve.
void addPlotCursor(Overlay2D& o, const Plot& pl) {
    const SceneState& s = pl.s;
    const double hNow = s.h * (s.isTwoKey() ? pl.xScale : 1.0);
    o.lines.push_back(
        {{pl.toPx(hNow, 0.0), pl.toPx(hNow, pl.g.yMax)}, pl.pal.cursor, 1.5f * pl.pxScale});
    for (Method m : pl.shown) {
        double w = pl.progress    ? progressShare(s, orientationAt(s, m, s.h))
                   : s.isTwoKey() ? angularSpeed(m, s.p(), s.q(), s.h, s.interpOptions())
                                  : sequenceSpeed(s.sequence, sequenceOptions(s, m), s.h, +1);
        if (!std::isfinite(w)) continue;
        o.markers.push_back(
            {pl.toPx(hNow, w * pl.yScale), curveColor(s, m), 7.0f * pl.pxScale, true});
    }
}

// A legend row's sample, dashed: from x0 to x1 at height y.
void addDashedSample(Overlay2D& o, float x0, float x1, float y, const glm::vec4& color, float width,
                     float pxScale) {
    Polyline l{{glm::vec3(x0, y, 0), glm::vec3(x1, y, 0)}, color, width};
    for (Polyline& d : dashed(l, 4.0f * pxScale, 3.0f * pxScale))
        o.lines.push_back(std::move(d));
}

// The legend inside the plot, in legendFit's columns: the speed plot's top-right (its text to the
// left of the samples, the columns leftwards), the progress plot's top-left (its text to the
// right of the samples, where curves from (0, 0) to (1, 1) are not).
void addLegend(Overlay2D& o, const Plot& pl) {
    const float font = pl.legendFont, small = pl.legendSmall;
    const std::vector<LegendEntry> entries = legendEntries(pl);
    for (size_t i = 0; i < entries.size(); ++i) {
        const LegendEntry& e = entries[i];
        const float col = float(i / size_t(pl.legendPerColumn)), row = float(i % size_t(pl.legendPerColumn));
        const float ly = pl.g.plot.y0 + 0.9f * font + 1.25f * font * row;
        float s0, s1;
        if (pl.progress) {
            s0 = pl.g.plot.x0 + 0.6f * font + col * pl.legendColumnW;
            s1 = s0 + 1.8f * font;
            o.texts.push_back({e.text, {s0 + 2.2f * font, ly}, e.textColor, small, TextAlign::Left});
        } else {
            // The first column leftmost, so that the rows read left to right.
            const float columns = float((entries.size() + size_t(pl.legendPerColumn) - 1) / size_t(pl.legendPerColumn));
            s1 = pl.g.plot.x1 - 0.5f * font - (columns - 1.0f - col) * pl.legendColumnW;
            s0 = s1 - 1.8f * font;
            o.texts.push_back({e.text, {s1 - 2.2f * font, ly}, e.textColor, small, TextAlign::Right});
        }
        if (e.dashedSample)
            addDashedSample(o, s0, s1, ly, e.sampleColor, e.sampleWidth, pl.pxScale);
        else
            o.lines.push_back({{glm::vec3(s0, ly, 0), glm::vec3(s1, ly, 0)}, e.sampleColor, e.sampleWidth});
    }
}

// One plot in `panel`: omega against h, or (progressPlot, two keys) the progress. g receives its
// geometry (FrameData::graph for the main plot).
void addGraph(FrameData& f, const SceneState& s, const RectPx& panel, bool progressPlot,
              GraphLayout& g) {
    g.visible = panel.width() > 40.0f && panel.height() > 40.0f;
    if (!g.visible) return;
    Plot pl{s, themePalette(s.theme), g};
    // The UI scale's size, but never so large that the axes' box is squeezed flat or the title
    // (~15 em) runs out of the panel.
    pl.font = std::min({15.0f * f.textScale, panel.height() / 9.0f, panel.width() / 15.5f});
    pl.small = pl.font * (13.0f / 15.0f);
    pl.pxScale = f.pxScale;
    const bool seconds = placePlot(g, s, panel, pl.font);
    double h0 = 0, h1 = 1;
    hRange(s, h0, h1);
    pl.xScale = xScaleOf(s);
    // Progress (two keys): a share of the whole angle, whatever the duration.
    pl.progress = progressPlot && s.isTwoKey();
    const SpeedUnit unit = speedUnit(s);
    pl.yScale = pl.progress ? 1.0 : unit.perRad;
    g.yUnit = pl.progress ? "share of the whole angle" : unit.name;
    pl.shown = shownMethods(s);
    const double maxValue = buildPlotCurves(pl, h0, h1);
    legendFit(pl);
    g.yMax = plotTop(pl, maxValue);

    Overlay2D& o = f.overlay;
    addPanelFills(o, g.panel, pl.pal.graphPanel, g.plot, pl.pal.graphBox);
    addYAxis(o, pl);
    addXAxis(o, g, s, seconds, pl.font, pl.small, pl.pal, &pl.pal.graphGrid, f.pxScale);
    addKeyMarkers(o, pl);
    addGraphTitle(o, pl);
    addPlotCurves(o, pl);
    addPlotCursor(o, pl);
    addLegend(o, pl);
}

// The strip's cells in its band (addStrip): side by side (strip 1) one row, a column per shown
// method, the names below; strip N a row per method (at most kMaxStripRows), N columns, the
// names on the left and the h of each column above.
struct StripGrid {
    std::vector<Method> methods;
    bool sideBySide = true;
    int n = 1, rows = 1, cols = 1; // n: copies a method
    float font = 0, labelW = 0, top = 0, bottom = 0, cellW = 0, cellH = 0;

    glm::vec2 cellCentre(const RectPx& band, int r, int k) const {
        return {band.x0 + labelW + (float(k) + 0.5f) * cellW,
                band.y0 + top + (float(r) + 0.5f) * cellH};
    }
};

// nullopt when the band or its cells are too small to show a copy.
std::optional<StripGrid> stripGrid(const SceneState& s, const RectPx& band, float textScale) {
    if (!(band.width() > 8.0f && band.height() > 8.0f)) return std::nullopt;
    StripGrid g;
    g.methods = shownMethods(s);
    g.sideBySide = s.strip == 1;
    if (!g.sideBySide && int(g.methods.size()) > kMaxStripRows) g.methods.resize(kMaxStripRows);
    g.n = g.sideBySide ? 1 : std::max(2, s.strip);
    g.rows = g.sideBySide ? 1 : int(g.methods.size());
    g.cols = g.sideBySide ? int(g.methods.size()) : g.n;
    g.font = 13.0f * textScale;
    g.labelW = g.sideBySide ? 0.0f : 6.5f * g.font;
    g.top = g.sideBySide ? 0.0f : 1.1f * g.font;
    g.bottom = g.sideBySide ? 1.2f * g.font : 0.0f;
    g.cellW = (band.width() - g.labelW) / float(g.cols);
    g.cellH = (band.height() - g.top - g.bottom) / float(g.rows);
    if (!(g.cellW > 4.0f && g.cellH > 4.0f)) return std::nullopt;
    return g;
}

// The copies' scale: ~85 % of a cell, from the world units a pixel spans at the origin's depth,
// measured through the camera itself.
float stripScale(const FrameData& f, const RectPx& band, const StripGrid& g) {
    const glm::vec2 c{0.5f * (band.x0 + band.x1), 0.5f * (band.y0 + band.y1)};
    const float perPx =
        glm::length(pointAtPixel(f.camera, c + glm::vec2(1.0f, 0.0f)) - pointAtPixel(f.camera, c));
    return 0.85f * 0.5f * std::min(g.cellW, g.cellH) * perPx / kModelRadius;
}

// Strip N: each row's method, named on the left in its colour.
void addStripRowNames(FrameData& f, const SceneState& s, const RectPx& band, const StripGrid& g) {
    for (int r = 0; r < g.rows; ++r)
        f.overlay.texts.push_back({curveLabel(s, g.methods[size_t(r)]),
                                   {band.x0, g.cellCentre(band, r, 0).y},
                                   curveColor(s, g.methods[size_t(r)]),
                                   g.font,
                                   TextAlign::Left});
}

// The strip: copies of the object in the band below the sphere, each placed on the plane through
// the origin where it lands in its cell (pointAtPixel) and scaled to fill ~85 % of it, so that it
// is drawn by the same camera and light as the object itself. Side by side (strip 1): one per
// shown method at h, its name under it. Strip N: N copies at equal h over the ticks' span
// (tickSpan), one row per method, its name on the left and the h of each column above the
// first row.
void addStrip(FrameData& f, const SceneState& s, const FrameLayout& lay) {
    const RectPx& band = lay.strip;
    const std::optional<StripGrid> grid = stripGrid(s, band, f.textScale);
    if (!grid) return;
    const StripGrid& g = *grid;
    const float scale = stripScale(f, band, g);
    const auto [h0, h1] = tickSpan(s);
    const glm::vec4 dim = themePalette(s.theme).dimText;
    for (int r = 0; r < g.rows; ++r)
        for (int k = 0; k < g.cols; ++k) {
            const Method m = g.methods[size_t(g.sideBySide ? k : r)];
            const double h = g.sideBySide ? s.h : h0 + (h1 - h0) * double(k) / double(g.n - 1);
            const Quatd q = normalisedOrIdentity(orientationAt(s, m, h));
            const glm::vec2 at = g.cellCentre(band, r, k);
            f.ghosts.push_back({glm::quat(float(q.w), float(q.x), float(q.y), float(q.z)),
                                pointAtPixel(f.camera, at), scale, 1.0f});
            if (g.sideBySide)
                f.overlay.texts.push_back({curveLabel(s, m),
                                           {at.x, band.y1 - 0.45f * g.font},
                                           curveColor(s, m),
                                           g.font,
                                           TextAlign::Center});
            if (!g.sideBySide && r == 0)
                f.overlay.texts.push_back({formatNumber(h, (h1 - h0) / double(g.n - 1)),
                                           {at.x, band.y0 + 0.55f * g.font},
                                           dim,
                                           g.font,
                                           TextAlign::Center});
        }
    if (!g.sideBySide) addStripRowNames(f, s, band, g);
}

// The component plot as it is built, as Plot is for the graph: four rows (w, x, y, z) on one
// x axis, each shown method's q at the samples' h. The steps below (addComponents) each add one
// part of it to the overlay.
struct ComponentsPlot {
    const SceneState& s;
    const ThemePalette& pal;
    GraphLayout& g;
    float font = 0, small = 0, pxScale = 1;
    float rowH = 0;       // a row's height: a quarter of the plot
    bool seconds = false; // x in seconds (placePlot)
    double xScale = 1;
    std::vector<Method> shown{};
    std::vector<double> hs{};                 // the samples' h (time for sequences)
    std::vector<DrawnPath> values{};          // per shown method, q at each of hs, as drawn

    // Where value y of row r (0 w, 1 x, 2 y, 3 z) lands at x: 0 in the row's middle, +-yMax
    // 0.42 of a row from it.
    glm::vec3 toPx(double x, int row, double y) const {
        const double tx = (x - g.xMin) / (g.xMax - g.xMin);
        const double ty = std::clamp(y / g.yMax, -1.02, 1.02);
        const float mid = g.plot.y0 + (float(row) + 0.5f) * rowH;
        return glm::vec3(float(g.plot.x0 + tx * g.plot.width()), float(mid - ty * 0.42 * rowH),
                         0.0f);
    }
};

// Component r of q: 0 w, 1 x, 2 y, 3 z.
double component(const Quatd& q, int r) {
    return r == 0 ? q.w : r == 1 ? q.x : r == 2 ? q.y : q.z;
}

// The plot's font and box in the panel (placePlot); false, and g.visible false, when the panel
// has no room for four rows.
bool placeComponents(ComponentsPlot& c, const RectPx& panel, float textScale) {
    GraphLayout& g = c.g;
    g.visible = panel.width() > 40.0f && panel.height() > 60.0f;
    if (!g.visible) return false;
    c.font = std::min({15.0f * textScale, panel.height() / 11.0f, panel.width() / 15.5f});
    c.small = c.font * (13.0f / 15.0f);
    c.seconds = placePlot(g, c.s, panel, c.font);
    if (!(g.plot.width() > 8.0f && g.plot.height() > 16.0f)) {
        g.visible = false;
        return false;
    }
    c.rowH = g.plot.height() / 4.0f;
    return true;
}

// Each shown method's q over the h range: kGraphSteps samples, at least 8 a key for sequences.
// The rows' scale, g.yMax: 1, past it only for raw LERP extrapolated.
void sampleComponents(ComponentsPlot& c) {
    const SceneState& s = c.s;
    double h0 = 0, h1 = 1;
    hRange(s, h0, h1);
    const int perKey = int(std::min<size_t>(8 * s.sequence.keys.size(), size_t(INT_MAX)));
    c.hs = hValues(
        h0, h1,
        s.isTwoKey() ? kGraphSteps
                     : std::min(std::max(kGraphSteps, perKey), plotSampleBudget(c.g.plot.width())));
    double maxAbs = 1.0;
    for (Method m : c.shown) {
        c.values.push_back(drawnPath(PreparedOrientation(s, m), c.hs));
        for (const Quatd& q : c.values.back().xs)
            for (double v : {q.w, q.x, q.y, q.z})
                if (std::isfinite(v)) maxAbs = std::max(maxAbs, std::abs(v));
    }
    c.g.yMax = maxAbs > 1.0 + 1e-9 ? niceCeil(maxAbs) : 1.0;
}

// The rows share one scale: +yMax and -yMax said once, beside the first row.
void addComponentScale(Overlay2D& o, const ComponentsPlot& c) {
    const GraphLayout& g = c.g;
    for (double y : {g.yMax, -g.yMax})
        o.texts.push_back({formatNumber(y, g.yMax),
                           {g.plot.x0 - 0.3f * c.font, c.toPx(g.xMin, 0, y).y},
                           c.pal.dimText,
                           0.8f * c.small,
                           TextAlign::Right});
}

// Each row: its zero line, a line between it and the row above, its name on the left; the
// scale by the first row where there is room for it.
void addComponentRows(Overlay2D& o, const ComponentsPlot& c) {
    const GraphLayout& g = c.g;
    const float px = c.pxScale;
    const char* names[4] = {"w", "x", "y", "z"};
    for (int r = 0; r < 4; ++r) {
        o.lines.push_back({{c.toPx(g.xMin, r, 0.0), c.toPx(g.xMax, r, 0.0)}, c.pal.graphGrid, px});
        if (r > 0) {
            const float y = g.plot.y0 + float(r) * c.rowH;
            o.lines.push_back(
                {{glm::vec3(g.plot.x0, y, 0), glm::vec3(g.plot.x1, y, 0)}, c.pal.graphGrid, px});
        }
        o.texts.push_back({names[r],
                           {g.plot.x0 - 1.6f * c.font, c.toPx(g.xMin, r, 0.0).y},
                           c.pal.text,
                           c.font,
                           TextAlign::Center});
        if (r == 0 && c.rowH > 2.6f * c.small) addComponentScale(o, c);
    }
}

// The title, and the methods' names in their colours right-aligned in the title row (the graph,
// which has the legend, may be hidden): shrunk to the room the title leaves them, and left out
// where that would make them smaller than half the title's size, so they never cover it.
void addComponentsTitle(Overlay2D& o, const ComponentsPlot& c) {
    const RectPx& panel = c.g.panel;
    const float y = panel.y0 + 0.95f * c.font;
    const char* title = "components of q(h)";
    const float titleX = panel.x0 + 0.7f * c.font;
    o.texts.push_back({title, {titleX, y}, c.pal.text, c.font, TextAlign::Left});
    const float room = c.g.plot.x1 - (titleX + estimatedTextWidthPx(title, c.font) + c.font);
    // At 1 px: each name (0.62 em a character: its capitals) and an em after it.
    float names = 0.0f;
    for (Method m : c.shown) names += 0.62f * float(curveLabel(c.s, m).size()) + 1.0f;
    const float small = std::min(c.small, room / std::max(names, 1.0f));
    if (!(small >= 0.5f * c.font)) return;
    float lx = c.g.plot.x1;
    for (size_t k = c.shown.size(); k-- > 0;) {
        const std::string name = curveLabel(c.s, c.shown[k]);
        o.texts.push_back({name, {lx, y}, curveColor(c.s, c.shown[k]), small, TextAlign::Right});
        lx -= (0.62f * float(name.size()) + 1.0f) * small;
    }
}

// Sequences: a dashed vertical line through the four rows at each key's time.
void addComponentKeyLines(Overlay2D& o, const ComponentsPlot& c) {
    if (c.s.isTwoKey()) return;
    const float px = c.pxScale;
    for (size_t i : decoratedKeys(c.s)) {
        const double kt = c.s.sequence.keys[i].time;
        c.g.keyMarkers.push_back(kt);
        const Polyline l{{c.toPx(kt, 0, 1.19 * c.g.yMax), c.toPx(kt, 3, -1.19 * c.g.yMax)},
                         c.pal.keyLine,
                         1.2f * px};
        for (Polyline& d : dashed(l, 5.0f * px, 3.0f * px))
            o.lines.push_back(std::move(d));
    }
}

// Each method's four curves in its colour.
void addComponentCurves(Overlay2D& o, const ComponentsPlot& c) {
    for (size_t k = 0; k < c.shown.size(); ++k)
        for (int r = 0; r < 4; ++r) {
            Polyline line{{}, curveColor(c.s, c.shown[k]), 2.0f * c.pxScale};
            for (size_t i = 0; i < c.hs.size(); ++i)
                line.points.push_back(c.toPx(c.hs[i] * c.xScale, r, component(c.values[k].xs[i], r)));
            o.lines.push_back(std::move(line));
        }
}

// The cursor at the current h through all four rows, a dot on each curve.
void addComponentsCursor(Overlay2D& o, const ComponentsPlot& c) {
    const SceneState& s = c.s;
    const double hNow = s.h * (s.isTwoKey() ? c.xScale : 1.0);
    const float x = c.toPx(hNow, 0, 0).x;
    o.lines.push_back({{glm::vec3(x, c.g.plot.y0, 0), glm::vec3(x, c.g.plot.y1, 0)},
                       c.pal.cursor,
                       1.5f * c.pxScale});
    for (size_t k = 0; k < c.shown.size(); ++k) {
        const Method m = c.shown[k];
        const Quatd q = c.values[k].onPath(s.h, orientationAt(s, m, s.h)); // on the drawn curve
        for (int r = 0; r < 4; ++r) {
            const double v = component(q, r);
            if (std::isfinite(v))
                o.markers.push_back({c.toPx(hNow, r, v), curveColor(s, m), 6.0f * c.pxScale, true});
        }
    }
}

// The component curves: w, x, y and z of each shown method's q(h) against h (time for
// sequences), four rows on one x axis, the methods in their colours, the cursor and key lines
// as in the graph. Raw LERP's components are straight lines: it mixes p and q linearly.
void addComponents(FrameData& f, const SceneState& s, const RectPx& panel, GraphLayout& g) {
    ComponentsPlot c{s, themePalette(s.theme), g};
    if (!placeComponents(c, panel, f.textScale)) return;
    c.pxScale = f.pxScale;
    c.xScale = xScaleOf(s);
    c.shown = shownMethods(s);
    sampleComponents(c);
    Overlay2D& o = f.overlay;
    addPanelFills(o, panel, c.pal.graphPanel, g.plot, c.pal.graphBox);
    addComponentRows(o, c);
    addXAxis(o, g, s, c.seconds, c.font, c.small, c.pal, nullptr, f.pxScale);
    addComponentsTitle(o, c);
    addComponentKeyLines(o, c);
    addComponentCurves(o, c);
    addComponentsCursor(o, c);
}

// The object at the displayed orientation with its axis triad, the glass sphere with its grid,
// in the theme's colours.
void addObjectAndSphere(FrameData& f, const SceneState& s, const ThemePalette& pal) {
    const Quatd qd = displayedOrientation(s);
    f.object.orientation = glm::quat(float(qd.w), float(qd.x), float(qd.y), float(qd.z));
    f.showObject = s.views.object;
    f.showSphere = s.views.sphere;
    f.background = pal.background;
    f.sphereGlass = pal.sphereGlass;
    f.sphereRim = pal.sphereRim;
    if (f.showSphere) f.sphereGrid = sphereGridLines(pal, f.pxScale);
    if (f.showObject) addAxisTriad(f, f.object.orientation, s.theme);
}

// On the sphere: each shown method's trace with its ticks, the reference beneath them, and the
// current-h markers last so that they sit on top of the ticks.
void addTraces(FrameData& f, const SceneState& s) {
    if (!f.showSphere) return;
    const Vec3d axis = unitTraceAxis(s);
    for (Method m : shownMethods(s))
        f.traces.push_back(buildTrace(s, m, axis, f.height));
    if (const std::optional<SceneState> pw = referenceScene(s, nullptr)) {
        // Thin and faint: the corners SQUAD rounds (piecewise SLERP through the same keys), or
        // the other arc of q vs -q (SLERP the long way when the short one is shown, and back).
        const MethodTrace ref = buildTrace(*pw, Method::Slerp, axis, f.height);
        glm::vec4 c = methodColor(Method::Slerp, s.theme);
        c.a = 0.45f;
        f.lines3d.push_back({ref.path, c, 1.2f * f.pxScale, 0.35f});
    }
    for (const MethodTrace& t : f.traces) {
        f.lines3d.push_back({t.path, t.color, 2.6f * f.pxScale, 0.35f});
        for (const glm::vec3& tick : t.ticks)
            f.markers3d.push_back({tick * kTickLift, t.color, kTickSizePx * f.pxScale, false});
    }
    for (const MethodTrace& t : f.traces)
        f.markers3d.push_back({t.current * 1.006f, t.color, 14.0f * f.pxScale, true});
}

// Key tips on the sphere, labelled p and q (1, 2, 3... for sequences), each with a small
// translucent copy of the object at that key's orientation just outside the sphere.
// Keys whose tips coincide (same traced axis, e.g. a turn about that axis) share one label
// ("1, 3") and their ghosts stack outwards, so that every key stays visible.
void addKeyTips(FrameData& f, const SceneState& s, const ThemePalette& pal, const RectPx& room) {
    if (!s.views.sphere) return;
    std::vector<std::pair<size_t, glm::vec3>> ghostAt; // key index, position: in key order below
    std::vector<TextItem> labels;
    for (const KeyMark& k : keyMarks(s)) {
        const glm::vec3 px = projectToPixel(f.camera, k.tip * 1.10f);
        labels.push_back({k.label, {px.x, px.y}, pal.keyLabel, 15.0f * f.textScale, TextAlign::Center});
        for (size_t j = 0; j < k.keys.size(); ++j)
            ghostAt.push_back({k.keys[j], k.ghostPositions[j]});
    }
    // Tips a few degrees apart (not merged into one mark) would print "pq": kept apart.
    separateKeyLabels(labels, room);
    f.overlay.texts.insert(f.overlay.texts.end(), labels.begin(), labels.end());
    std::sort(ghostAt.begin(), ghostAt.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [key, pos] : ghostAt) {
        const Quatd g = normalisedOrIdentity(s.sequence.keys[key].q);
        f.ghosts.push_back(
            {glm::quat(float(g.w), float(g.x), float(g.y), float(g.z)), pos, kGhostScale, 0.55f});
    }
}

// A lesson step's band: its title on the left, "3 / 14" on the right, the caption below.
void addSlideBand(FrameData& f, const SceneState& s, const FrameLayout& lay) {
    if (lay.slide.empty()) return;
    const float m = 8.0f * f.pxScale;
    const ThemePalette& band = themePalette(s.theme);
    f.overlay.rects.push_back({lay.slide, band.panelBg});
    const float titleY = m + 0.65f * lay.slideTitlePx;
    f.overlay.texts.push_back({s.slide.title,
                               {lay.slide.x0 + 2.0f * m, titleY},
                               band.keyLabel,
                               lay.slideTitlePx,
                               TextAlign::Left});
    f.overlay.texts.push_back({s.slide.counter,
                               {lay.slide.x1 - 2.0f * m, titleY},
                               band.dimText,
                               lay.slideTitlePx,
                               TextAlign::Right});
    float y = m + 1.35f * lay.slideTitlePx + 0.6f * lay.slideCaptionPx;
    for (const std::string& line : lay.slideCaption) {
        f.overlay.texts.push_back(
            {line, {lay.slide.x0 + 2.0f * m, y}, band.text, lay.slideCaptionPx, TextAlign::Left});
        y += 1.3f * lay.slideCaptionPx;
    }
}

// The band of numbers (FrameLayout::numbers): the labels in the text's colour, each method's
// values in its colour, the dots dim, on the panels' backing.
void addNumbersBand(FrameData& f, const SceneState& s, const FrameLayout& lay) {
    if (lay.numbers.empty()) return;
    const ThemePalette& pal = themePalette(s.theme);
    f.overlay.rects.push_back({lay.numbers, pal.panelBg});
    for (const BandText& t : lay.numbersText) {
        const glm::vec4 color = t.piece.method                         ? curveColor(s, *t.piece.method)
                                : t.piece.kind == BandPiece::Separator ? pal.dimText
                                : t.piece.kind == BandPiece::Label     ? pal.keyLabel
                                                                       : pal.text;
        f.overlay.texts.push_back({t.piece.text, t.pos, color, lay.numbersPx, TextAlign::Left});
    }
}

// The graph in its panel: omega or the progress; for GraphMode::Both (two keys) omega on the
// left and the progress beside it, the two readings of the same motion.
void addGraphs(FrameData& f, const SceneState& s, const FrameLayout& lay) {
    if (!(s.graphMode == GraphMode::Both && s.isTwoKey())) {
        addGraph(f, s, lay.graph, s.graphMode == GraphMode::Progress, f.graph);
        return;
    }
    const RectPx& gp = lay.graph;
    const float split = gp.x0 + 0.58f * gp.width();
    GraphLayout beside;
    addGraph(f, s, {gp.x0, gp.y0, split - 4.0f * f.pxScale, gp.y1}, false, f.graph);
    addGraph(f, s, {split + 4.0f * f.pxScale, gp.y0, gp.x1, gp.y1}, true, beside);
}

} // namespace

Quatd displayedOrientation(const SceneState& s) {
    const Method m = s.methods.empty() ? Method::Slerp : s.methods.front();
    return normalisedOrIdentity(orientationAt(s, m, s.h));
}

std::vector<Polyline> dashed(const Polyline& line, float dashPx, float gapPx) {
    const size_t n = line.points.size();
    // Any unit: pixels for the overlay, world units for the S^3 view's diameters (0.05 long).
    // kMaxDashes bounds the count whatever the lengths.
    if (n < 2 || !(dashPx > 0.0f) || !(gapPx >= 0.0f)) return {line};
    constexpr float kMaxDashes =
        4096.0f; // a line far off screen is drawn solid, not in 10^9 dashes
    // Arc length at each vertex; dash k covers [k period, k period + dashPx].
    std::vector<float> cum(n, 0.0f);
    for (size_t i = 1; i < n; ++i)
        cum[i] = cum[i - 1] + glm::length(line.points[i] - line.points[i - 1]);
    const float total = cum.back(), period = dashPx + gapPx;
    if (!std::isfinite(total) || total / period > kMaxDashes) return {line};
    size_t seg = 0; // segment [seg, seg + 1] holds the arc length asked for last (never goes back)
    auto pointAt = [&](float a) {
        while (seg + 2 < n && cum[seg + 1] < a)
            ++seg;
        const float len = cum[seg + 1] - cum[seg];
        const float t = len > 0.0f ? std::clamp((a - cum[seg]) / len, 0.0f, 1.0f) : 0.0f;
        return line.points[seg] + (line.points[seg + 1] - line.points[seg]) * t;
    };
    std::vector<Polyline> out;
    for (int k = 0; float(k) * period < total; ++k) {
        const float a0 = float(k) * period, a1 = std::min(a0 + dashPx, total);
        Polyline d{{pointAt(a0)}, line.color, line.widthPx, line.backFade};
        for (size_t i = seg + 1; i < n && cum[i] < a1; ++i)
            d.points.push_back(line.points[i]);
        d.points.push_back(pointAt(a1));
        out.push_back(std::move(d));
    }
    return out;
}

FrameData buildFrame(const SceneState& s, int width, int height) {
    FrameData f;
    f.width = std::max(width, 1);
    f.height = std::max(height, 1);
    const FrameLayout lay = frameLayout(s, f.width, f.height);
    f.pxScale = lay.pxScale;
    f.textScale = lay.textScale;
    f.camera = sceneCamera(s, f.width, f.height);
    const ThemePalette& pal = themePalette(s.theme);
    addObjectAndSphere(f, s, pal);
    addTraces(f, s);
    addKeyTips(f, s, pal, lay.scene);
    addStrip(f, s, lay);
    addS3View(f, s, lay);
    addSlideBand(f, s, lay);
    addNumbersBand(f, s, lay);
    addGraphs(f, s, lay);
    addComponents(f, s, lay.components, f.components);
    return f;
}

} // namespace slerpviz
