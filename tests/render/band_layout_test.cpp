// The band of numbers as laid out (layout.hpp, GL-free): every number a shipped deck's caption
// names is in its reveal's band, and the band is drawn whole inside the window, at both projector
// sizes and UI scales 1 to 2.5: every piece inside the band, none over another, nothing left out,
// the panels, the graph and the scene below it.
#include "render/frame.hpp"
#include "render/layout.hpp"
#include "scene/deck.hpp"
#include "scene/number_band.hpp"
#include "scene/scene_io.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

namespace slerpviz {
namespace {

namespace fs = std::filesystem;

const fs::path kLessons = fs::path(SLERPVIZ_SOURCE_DIR) / "assets/lessons";

// What a caption says that names a number, and the readouts that show it (any one will do).
// Written from the captions' words, not from the decks' "numbers": a caption that names a
// number without its band showing it fails here.
struct NamedNumber {
    const char* words;
    std::vector<Readout> shownBy;
};
const std::vector<NamedNumber>& namedNumbers() {
    static const std::vector<NamedNumber> table{
        {"times its slowest", {Readout::SpeedRatio}},
        {"max/min", {Readout::SpeedRatio}},
        {"curvature", {Readout::Kappa, Readout::Form5Kappa}},
        {"\xCE\xBA", {Readout::Kappa, Readout::Form5Kappa}}, // kappa
        {"pq \xE2\x89\xA0 qp", {Readout::Form5}},
        {"add past \xCF\x80", {Readout::Form5}},
        {"residual", {Readout::Symmetry}},
        {"|q(h)|", {Readout::Norm}},
        {"||Slerp| \xE2\x88\x92 1|", {Readout::NormError, Readout::Norm}},
        {"cos \xCE\xA9 = p\xC2\xB7q", {Readout::CosArc}},
        {"sin weights", {Readout::Weights}},
        {"\xC2\xB0 of S\xC2\xB3", {Readout::Arcs}},
    };
    return table;
}

std::vector<fs::path> shippedDecks() {
    std::vector<fs::path> decks;
    for (const auto& e : fs::directory_iterator(kLessons)) {
        std::ifstream in(e.path());
        const std::string text((std::istreambuf_iterator<char>(in)), {});
        if (text.find("\"slerpviz-deck\"") != std::string::npos) decks.push_back(e.path());
    }
    return decks;
}

struct Size {
    int w, h;
};
constexpr Size kProjectors[] = {{1024, 768}, {1920, 1080}};
constexpr double kScales[] = {1.0, 1.25, 1.5, 1.75, 2.0, 2.25, 2.5};

// The band of `s` at w x h: whole, inside the window, its pieces inside it and apart, and the
// rest of the layout below it. Returns a failure message, empty when it holds.
std::string bandWhole(const SceneState& s, int w, int h) {
    const FrameLayout lay = frameLayout(s, w, h);
    const RectPx window{0, 0, float(w), float(h)};
    if (lay.numbers.empty()) return "no band";
    if (!window.contains(lay.numbers)) return "the band passes the window's edge";
    if (!lay.slide.empty() && lay.numbers.y0 < lay.slide.y1) return "the band is over the title band";
    size_t expected = 0;
    for (const BandRow& row : bandRows(s)) expected += row.size();
    size_t values = 0, drawn = 0;
    for (const BandRow& row : bandRows(s))
        for (const BandPiece& p : row) values += p.kind != BandPiece::Separator;
    for (const BandText& t : lay.numbersText) drawn += t.piece.kind != BandPiece::Separator;
    if (drawn != values) return "drew " + std::to_string(drawn) + " of " + std::to_string(values) + " labels and values";
    if (lay.numbersText.size() > expected) return "more pieces than the rows hold";
    for (size_t i = 0; i < lay.numbersText.size(); ++i) {
        const BandText& a = lay.numbersText[i];
        if (!lay.numbers.contains(a.box)) return "\"" + a.piece.text + "\" leaves the band";
        for (size_t j = i + 1; j < lay.numbersText.size(); ++j)
            if (a.box.meets(lay.numbersText[j].box))
                return "\"" + a.piece.text + "\" is over \"" + lay.numbersText[j].piece.text + "\"";
    }
    for (const RectPx* r : {&lay.controls, &lay.readouts, &lay.graph, &lay.components, &lay.scene, &lay.s3})
        if (r->meets(lay.numbers)) return "a panel or view is under the band";
    return {};
}

TEST(BandLayout, EveryCaptionNumberOfTheShippedDecksIsOnScreenInItsReveal) {
    const std::vector<fs::path> decks = shippedDecks();
    ASSERT_FALSE(decks.empty());
    std::map<std::string, int> named; // caption words -> stages that name them
    for (const fs::path& path : decks) {
        const DeckLoad load = loadDeckFile(path.string());
        ASSERT_TRUE(load.ok) << load.error;
        DeckWalk walk(load.deck);
        while (const DeckView* v = walk.next()) {
            const std::string where = path.filename().string() + " step " + v->counter + " stage " +
                                      std::to_string(v->cursor.stage);
            bool needsBand = false;
            for (const NamedNumber& n : namedNumbers()) {
                if (v->caption.find(n.words) == std::string::npos) continue;
                ++named[n.words];
                needsBand = true;
                bool shown = false;
                for (Readout r : n.shownBy)
                    shown = shown || std::find(v->scene.band.begin(), v->scene.band.end(), r) !=
                                         v->scene.band.end();
                EXPECT_TRUE(shown) << where << ": the caption names \"" << n.words
                                   << "\" but the band does not show it";
            }
            if (!needsBand) continue;
            SceneState s = v->scene;
            s.slide = slideText(*v);
            for (const Size& size : kProjectors)
                for (double scale : kScales) {
                    s.uiScale = scale;
                    const std::string e = bandWhole(s, size.w, size.h);
                    EXPECT_TRUE(e.empty()) << where << " at " << size.w << "x" << size.h << " x" << scale << ": " << e;
                }
        }
    }
    // The lecture's captions name these (the list): a test that found none would pass
    // with the band removed.
    for (const char* words : {"times its slowest", "curvature", "pq \xE2\x89\xA0 qp", "residual", "|q(h)|",
                              "\xCE\xBA", "\xC2\xB0 of S\xC2\xB3"})
        EXPECT_GT(named[words], 0) << words;
}

// Outside a deck (N, --numbers default) the band is whole too, for two keys and a sequence, with
// every method shown at once: its values wrap, none is cut.
TEST(BandLayout, TheDefaultBandIsWholeWithEveryMethod) {
    SceneState s;
    s.methods.clear();
    for (int m = 0; m <= int(Method::Form5); ++m) s.methods.push_back(Method(m));
    s.band = defaultBand(s);
    for (const Size& size : kProjectors)
        for (double scale : kScales) {
            s.uiScale = scale;
            const std::string e = bandWhole(s, size.w, size.h);
            EXPECT_TRUE(e.empty()) << size.w << "x" << size.h << " x" << scale << ": " << e;
        }
}

// The target: capitals at least 1/25 of the window's height at UI scale 2 (DejaVu Sans's capitals
// are 0.626 of its pixel size), whatever the deck's band holds; the image test measures them.
TEST(BandLayout, CapitalsAreAt25thOfTheHeightAtScale2) {
    const DeckLoad load = loadDeckFile((kLessons / "lecture.json").string());
    ASSERT_TRUE(load.ok) << load.error;
    DeckWalk walk(load.deck);
    int bands = 0;
    while (const DeckView* v = walk.next()) {
        if (v->scene.band.empty()) continue;
        ++bands;
        SceneState s = v->scene;
        s.slide = slideText(*v);
        s.uiScale = 2.0;
        for (const Size& size : kProjectors) {
            const FrameLayout lay = frameLayout(s, size.w, size.h);
            EXPECT_GE(0.626f * lay.numbersPx, float(size.h) / 25.0f)
                << "step " << v->counter << " stage " << v->cursor.stage << " at " << size.w << "x" << size.h;
        }
    }
    EXPECT_GE(bands, 8);
}

} // namespace
} // namespace slerpviz

namespace slerpviz {
namespace {

// A text's box by the band's width estimate (DejaVu's advances, a little over), a line high.
RectPx textBox(const TextItem& t) {
    const float w = bandTextWidthPx(t.text, t.sizePx);
    const float x0 = t.align == TextAlign::Left     ? t.pos.x
                     : t.align == TextAlign::Center ? t.pos.x - 0.5f * w
                                                    : t.pos.x - w;
    return {x0, t.pos.y - 0.45f * t.sizePx, x0 + w, t.pos.y + 0.45f * t.sizePx};
}

SceneState lesson(const char* file) {
    const SceneLoad l = loadSceneFile((kLessons / file).string());
    EXPECT_TRUE(l.ok) << l.error;
    return l.state;
}

// The S^3 view's diameters (world units, 0.05 dashes) were drawn whole: the dash rule took any
// length under 0.5 for pixels too small to dash.
TEST(Dashes, AreDrawnInAnyUnit) {
    const Polyline diameter{{glm::vec3(-1, 0, 0), glm::vec3(1, 0, 0)}, glm::vec4(1), 1.0f, 1.0f};
    const std::vector<Polyline> d = dashed(diameter, 0.05f, 0.04f);
    EXPECT_EQ(d.size(), 23u); // 2 / 0.09 periods, the last one cut at the end
    for (const Polyline& p : d) EXPECT_LE(glm::length(p.points.back() - p.points.front()), 0.05f + 1e-5f);
    // And in the q and -q slide's S^3 view: each diameter in pieces, none longer than a dash.
    SceneState s = lesson("q_vs_minus_q.json");
    s.views.s3 = true;
    const FrameData f = buildFrame(s, 1024, 768);
    size_t shortPieces = 0;
    for (const Polyline& l : f.s3.lines)
        shortPieces += l.points.size() == 2 && glm::length(l.points[1] - l.points[0]) <= 0.05f + 1e-5f;
    EXPECT_GE(shortPieces, 2u * 15u); // two diameters, at least ~1.5 units long each
}

// Labels that must be told apart: the S^3 view's key labels (p, q, -p, -q) never touch, at the
// projector sizes and scales 1 to 2.5, on the q and -q slide and with the default keys.
TEST(Labels, KeyLabelsNeverOverprint) {
    const std::string minus = "\xE2\x88\x92";
    int checked = 0;
    for (const char* file : {"q_vs_minus_q.json", "default.json", "form5_departs.json"})
        for (const Size& size : kProjectors)
            for (double scale : kScales) {
                SceneState s = lesson(file);
                s.views.s3 = true;
                s.uiScale = scale;
                const FrameData f = buildFrame(s, size.w, size.h);
                std::vector<RectPx> boxes;
                std::vector<std::string> names;
                for (const TextItem& t : f.overlay.texts)
                    if (t.text == "p" || t.text == "q" || t.text == minus + "p" || t.text == minus + "q") {
                        const RectPx b = textBox(t);
                        for (size_t k = 0; k < boxes.size(); ++k)
                            EXPECT_FALSE(b.meets(boxes[k])) << file << " " << size.w << "x" << size.h << " x" << scale
                                                            << ": \"" << t.text << "\" over \"" << names[k] << "\"";
                        boxes.push_back(b);
                        names.push_back(t.text);
                    }
                checked += int(boxes.size());
            }
    EXPECT_GT(checked, 3 * 2 * 7 * 4);
    // On the unit sphere: p and q 8 degrees apart (not one mark: that takes 3), whose labels sat
    // on each other at UI scale 2.
    for (const Size& size : kProjectors)
        for (double scale : kScales) {
            SceneState s;
            s.sequence.keys[0].q = fromAxisAngleDeg({0, 0, 1}, 0.0);
            s.sequence.keys[1].q = fromAxisAngleDeg({0, 0, 1}, 8.0);
            s.uiScale = scale;
            std::vector<RectPx> boxes;
            for (const TextItem& t : buildFrame(s, size.w, size.h).overlay.texts)
                if (t.text == "p" || t.text == "q") boxes.push_back(textBox(t));
            ASSERT_EQ(boxes.size(), 2u);
            EXPECT_FALSE(boxes[0].meets(boxes[1])) << size.w << "x" << size.h << " x" << scale << ": p over q";
        }
}

// Legends never leave their plot nor cover its title or a curve: every stage of the lecture at
// both projector sizes and scales 1 to 2.5 (step 2 shows five forms), and the component curves'
// names never cover their title.
TEST(Legends, StayInTheirPlotOffTheCurvesAndTheTitle) {
    const DeckLoad load = loadDeckFile((kLessons / "lecture.json").string());
    ASSERT_TRUE(load.ok) << load.error;
    int legends = 0;
    DeckWalk walk(load.deck);
    while (const DeckView* v = walk.next()) {
        SceneState s = v->scene;
        s.slide = slideText(*v);
        if (!s.views.graph) continue;
        if (s.isTwoKey()) s.views.components = v->cursor.step == 1; // the five forms' rows too
        for (const Size& size : kProjectors)
            for (double scale : kScales) {
                s.uiScale = scale;
                const FrameData f = buildFrame(s, size.w, size.h);
                const std::string at = "step " + v->counter + " stage " + std::to_string(v->cursor.stage) + " " +
                                       std::to_string(size.w) + "x" + std::to_string(size.h) + " x" +
                                       std::to_string(scale);
                std::vector<std::string> names{"closed form", "SLERP's: h itself", "SLERP, long way (q)",
                                               "SLERP, short way (-q)"};
                for (Method m : shownMethods(s)) names.push_back(shortMethodLabel(m));
                const RectPx plot = f.graph.plot;
                // The plot's curves: its polylines of many points inside the plot's box.
                std::vector<const Polyline*> curves;
                for (const Polyline& l : f.overlay.lines)
                    if (l.points.size() > 20 && plot.contains(glm::vec2(l.points[l.points.size() / 2])))
                        curves.push_back(&l);
                for (const TextItem& t : f.overlay.texts) {
                    if (std::find(names.begin(), names.end(), t.text) == names.end()) continue;
                    const RectPx b = textBox(t);
                    if (!b.meets(plot) && !b.meets(f.graph.panel)) continue; // the strip's, the S^3 view's
                    if (f.components.visible && f.components.panel.meets(b)) {
                        // The components' names, in the title row: clear of "components of q(h)".
                        for (const TextItem& title : f.overlay.texts) {
                            if (title.text == "components of q(h)") {
                                EXPECT_FALSE(textBox(title).meets(b)) << at << ": \"" << t.text << "\" over its title";
                            }
                        }
                        EXPECT_TRUE(f.components.panel.contains(b)) << at << ": \"" << t.text << "\"";
                        continue;
                    }
                    ++legends;
                    EXPECT_TRUE(plot.contains(b)) << at << ": \"" << t.text << "\" leaves the plot";
                    for (const Polyline* c : curves)
                        for (const glm::vec3& p : c->points)
                            if (b.contains(glm::vec2(p))) {
                                ADD_FAILURE() << at << ": \"" << t.text << "\" covers a curve at (" << p.x << ", "
                                              << p.y << ")";
                                break;
                            }
                }
            }
    }
    EXPECT_GT(legends, 100);
}

} // namespace
} // namespace slerpviz
