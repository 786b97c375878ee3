// Reading a lesson deck (with the scene file's strict readers, scene_io_json.hpp) and walking it.
#include "deck.hpp"

#include "number_band.hpp"
#include "scene_io_json.hpp"

#include "io/files.hpp"
#include "io/quote.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <utility>

namespace slerpviz {

using nlohmann::json;
using namespace strict;

namespace {

constexpr const char* kStageFields = "show, methods, tab, homework_answer, caption, play, numbers";

// A list of view names (viewNames(), panels too): a ViewSet with those views on and the others off.
ViewSet viewList(const json& j, const std::string& where) {
    if (!j.is_array())
        fail(where, "expected an array of view names (" + viewNameList(true) + ")");
    ViewSet v{false, false, false, false, false, false, false};
    for (size_t i = 0; i < j.size(); ++i) {
        const std::string name = string(j[i], where + "[" + std::to_string(i) + "]");
        if (!turnOnView(v, name, true))
            fail(where, "unknown view " + jsonString(name) + " (" + viewNameList(true) + ")");
    }
    return v;
}

std::string oneLine(const json& j, const std::string& where) {
    const std::string s = string(j, where);
    if (s.find_first_of("\r\n") != std::string::npos) fail(where, "must be one line");
    return s;
}

// The teacher's notes: lines end with \n only, at most kMaxNotesChars code points.
std::string notes(const json& j, const std::string& where) {
    const std::string s = string(j, where);
    if (s.find('\r') != std::string::npos) fail(where, "lines end with \\n only");
    const size_t chars = size_t(std::count_if(s.begin(), s.end(), [](char c) {
        return (static_cast<unsigned char>(c) & 0xC0) != 0x80; // not a UTF-8 continuation byte
    }));
    if (chars > kMaxNotesChars)
        fail(where, std::to_string(chars) + " characters, at most " + std::to_string(kMaxNotesChars) +
                        " (the presenter screen's page)");
    return s;
}

std::string caption(const json& j, const std::string& where) {
    const std::string s = string(j, where);
    if (s.find('\r') != std::string::npos) fail(where, "lines end with \\n only");
    const long lines = 1 + std::count(s.begin(), s.end(), '\n');
    if (lines > kMaxCaptionLines)
        fail(where, "at most " + std::to_string(kMaxCaptionLines) + " lines, got " +
                        std::to_string(lines));
    size_t line = 1, chars = 0; // code points: UTF-8 bytes that do not continue one
    for (size_t i = 0; i <= s.size(); ++i) {
        if (i == s.size() || s[i] == '\n') {
            if (chars > kMaxCaptionLineChars)
                fail(where, "line " + std::to_string(line) + " has " + std::to_string(chars) +
                                " characters, at most " + std::to_string(kMaxCaptionLineChars) +
                                " (legible across the picture; break it with \\n, or shorten it)");
            ++line;
            chars = 0;
        } else if ((static_cast<unsigned char>(s[i]) & 0xC0) != 0x80) {
            ++chars;
        }
    }
    return s;
}

// A band's readout names (number_band.hpp's table), checked against the step's scene: a readout
// about p and q needs two keys.
std::vector<Readout> numbers(const json& j, const std::string& where, const SceneState& scene) {
    if (!j.is_array())
        fail(where, "expected an array of readout names (" + readoutNameList() + ")");
    std::vector<Readout> out;
    for (size_t i = 0; i < j.size(); ++i) {
        const std::string at = where + "[" + std::to_string(i) + "]";
        const std::string name = string(j[i], at);
        const std::optional<Readout> r = readoutNamed(name);
        if (!r) fail(at, "unknown readout " + jsonString(name) + " (" + readoutNameList() + ")");
        if (readoutInfo(*r).twoKeys && !scene.isTwoKey())
            fail(at, jsonString(name) + " is about two keys p and q; this step's scene has " +
                         std::to_string(scene.sequence.keys.size()) + " keys");
        out.push_back(*r);
    }
    return out;
}

ReadoutsTab tab(const json& j, const std::string& where) {
    return choice<ReadoutsTab>(j, where,
                               {{readoutsTabName(ReadoutsTab::Live), ReadoutsTab::Live},
                                {readoutsTabName(ReadoutsTab::Equivalence), ReadoutsTab::Equivalence},
                                {readoutsTabName(ReadoutsTab::Homework), ReadoutsTab::Homework}});
}

RevealStage readStage(const json& j, const std::string& where, const SceneState& scene) {
    const json& o = object(j, where);
    if (o.empty())
        fail(where,
             std::string("an empty stage reveals nothing (give one of ") + kStageFields + ")");
    for (auto it = o.begin(); it != o.end(); ++it) {
        const std::string& k = it.key();
        if (k != "show" && k != "methods" && k != "tab" && k != "homework_answer" &&
            k != "caption" && k != "play" && k != "numbers")
            fail(where + "." + clipped(k),
                 std::string("unknown reveal field (") + kStageFields + ")");
    }
    RevealStage r;
    if (o.contains("show")) {
        r.show = viewList(o["show"], where + ".show");
        if (!anyView(r.show)) fail(where + ".show", "an empty list reveals nothing");
    }
    if (o.contains("methods")) {
        const json& ms = o["methods"];
        if (!ms.is_array() || ms.empty())
            fail(where + ".methods", "expected a non-empty array of method names");
        for (size_t i = 0; i < ms.size(); ++i)
            r.methods.push_back(method(ms[i], where + ".methods[" + std::to_string(i) + "]"));
    }
    if (o.contains("tab")) r.tab = tab(o["tab"], where + ".tab");
    if (o.contains("homework_answer"))
        r.homeworkAnswer = boolean(o["homework_answer"], where + ".homework_answer");
    if (o.contains("caption")) r.caption = caption(o["caption"], where + ".caption");
    if (o.contains("play")) r.play = play(o["play"], where + ".play");
    if (o.contains("numbers")) r.numbers = numbers(o["numbers"], where + ".numbers", scene);
    return r;
}

std::string resolve(const std::string& baseDir, const std::string& path) {
    if (path.empty() || path[0] == '/' || baseDir.empty() || baseDir == ".") return path;
    return baseDir.back() == '/' ? baseDir + path : baseDir + "/" + path;
}

std::string folderOf(const std::string& path) {
    const size_t slash = path.rfind('/');
    if (slash == std::string::npos) return {};
    return slash == 0 ? "/" : path.substr(0, slash);
}

// True when the file at path is a JSON document of the deck format (read leniently: this only
// explains why the scene loader refused it).
bool isDeckFile(const std::string& path) {
    const InputFile in = readInputFile(path);
    if (!in.ok) return false;
    const json j = json::parse(in.bytes, nullptr, /*allow_exceptions=*/false);
    return j.is_object() && j.contains("format") && j["format"] == kDeckFormat;
}

// What the steps share while a deck is read: the deck's own folder and file, and the scene
// files read so far by their file's identity (device, inode), so that steps naming one file
// (by any spelling or link) read and parse it once.
struct DeckReading {
    std::string baseDir, deckPath;
    std::map<std::pair<dev_t, ino_t>, SceneState> scenes;
    std::set<std::string> models; // model files found readable
};

// A step's model must be there when the deck is read (66 naming the step), not when the step
// is reached in front of the class: each step shows its own. Read once a name (bounded, as the
// renderer reads it; whether it is a valid OBJ is the renderer's to say).
void checkModel(const std::string& path, DeckReading& reading) {
    if (path.empty() || reading.models.count(path)) return;
    const InputFile in = readInputFile(path);
    if (!in.ok) throw FieldError{"model: " + in.error, in.exitCode};
    reading.models.insert(path);
}

SceneState stepScene(const json& j, DeckReading& reading, std::string& scenePath) {
    if (j.is_object()) {
        try {
            return readScene(j);
        } catch (const FieldError& e) {
            throw FieldError{"scene." + e.message, e.exitCode};
        }
    }
    if (!j.is_string())
        fail("scene",
             std::string("expected a scene object or a scene file's path, got ") + j.type_name());
    const std::string given = j.get<std::string>();
    if (given.empty()) fail("scene", "empty path");
    scenePath = resolve(reading.baseDir, given);
    if (!reading.deckPath.empty() && sameFile(scenePath, reading.deckPath))
        fail("scene", jsonString(given) + " is this deck itself, not a scene");
    struct stat st {};
    const bool known = ::stat(scenePath.c_str(), &st) == 0;
    if (known)
        if (auto it = reading.scenes.find({st.st_dev, st.st_ino}); it != reading.scenes.end())
            return it->second;
    const SceneLoad l = loadSceneFile(scenePath);
    if (l.ok) {
        if (known) reading.scenes.emplace(std::make_pair(st.st_dev, st.st_ino), l.state);
        return l.state;
    }
    if (l.exitCode == 65 && isDeckFile(scenePath))
        fail("scene", jsonString(given) + " is a lesson deck, not a scene (decks do not nest)");
    throw FieldError{"scene: " + l.error, l.exitCode};
}

DeckStep readStep(const json& o, DeckReading& reading) {
    rejectUnknown(o,
                  {"title", "section", "caption", "notes", "scene", "show", "play", "tab",
                   "homework_answer", "numbers", "reveal"},
                  "");
    DeckStep s;
    if (o.contains("section")) s.section = oneLine(o["section"], "section");
    if (o.contains("caption")) s.caption = caption(o["caption"], "caption");
    if (o.contains("notes")) s.notes = notes(o["notes"], "notes");
    if (!o.contains("scene")) fail("scene", "missing (a scene object, or a scene file's path)");
    s.scene = stepScene(o["scene"], reading, s.scenePath);
    checkModel(s.scene.modelPath, reading);
    if (o.contains("show")) {
        // As a scene's view.views: an empty list would be a blank slide.
        if (o["show"].is_array() && o["show"].empty())
            fail("show", "no view named (expected a list of " + viewNameList(true) + ")");
        s.scene.views = viewList(o["show"], "show");
    }
    if (o.contains("play")) applyPlay(play(o["play"], "play"), s.scene);
    if (o.contains("tab")) s.tab = tab(o["tab"], "tab");
    if (o.contains("homework_answer"))
        s.homeworkAnswer = boolean(o["homework_answer"], "homework_answer");
    // The step's band; a stage's "numbers" replaces it. Not from the scene file: a band is a slide's.
    s.scene.band.clear();
    if (o.contains("numbers")) s.scene.band = numbers(o["numbers"], "numbers", s.scene);
    if (o.contains("reveal")) {
        const json& r = o["reveal"];
        if (!r.is_array())
            fail("reveal", std::string("expected an array of stages, got ") + r.type_name());
        for (size_t i = 0; i < r.size(); ++i)
            s.reveal.push_back(readStage(r[i], "reveal[" + std::to_string(i) + "]", s.scene));
    }
    return s;
}

Deck readDeck(const json& root, const std::string& baseDir, const std::string& deckPath) {
    object(root, "(document)");
    rejectUnknown(root, {"format", "version", "title", "steps"}, "");
    checkFormat(root, kDeckFormat, kDeckVersion);
    Deck d;
    DeckReading reading{baseDir, deckPath, {}, {}};
    size_t keys = 0; // in the steps' scenes so far
    if (root.contains("title")) d.title = oneLine(root["title"], "title");
    if (!root.contains("steps")) fail("steps", "missing (expected an array of at least one step)");
    const json& steps = root["steps"];
    if (!steps.is_array())
        fail("steps", std::string("expected an array of steps, got ") + steps.type_name());
    if (steps.empty()) fail("steps", "a deck needs at least one step");
    for (size_t i = 0; i < steps.size(); ++i) {
        // Messages name the step as the counter does (1-based) and by its title once it is known.
        std::string step = "step " + std::to_string(i + 1);
        try {
            const json& o = object(steps[i], step);
            if (!o.contains("title")) fail("title", "missing");
            const std::string title = oneLine(o["title"], "title");
            if (title.empty()) fail("title", "empty");
            step += " (" + jsonString(title) + ")";
            d.steps.push_back(readStep(o, reading));
            d.steps.back().title = title;
            keys += d.steps.back().scene.sequence.keys.size();
            if (keys > kMaxDeckKeys)
                fail("scene", "the steps' scenes hold more than " + std::to_string(kMaxDeckKeys) +
                                  " keys in all (the most a deck may have)");
        } catch (const FieldError& e) {
            throw FieldError{e.message.rfind(step, 0) == 0 ? e.message : step + ": " + e.message,
                             e.exitCode};
        }
    }
    return d;
}

// The duplicate-key pass names a path ("steps[2].reveal[0].show: duplicate key"); the rest of
// the loader names steps as the counter does ("step 3: reveal[0].show: ...").
std::string stepNamed(std::string error) {
    if (error.rfind("steps[", 0) != 0) return error;
    const size_t close = error.find(']');
    const std::string index = error.substr(6, close == std::string::npos ? 0 : close - 6);
    if (index.empty() || index.size() > 9 ||
        index.find_first_not_of("0123456789") != std::string::npos)
        return error;
    const std::string rest = error.substr(close + 1);
    return "step " + std::to_string(std::stol(index) + 1) +
           (rest.rfind('.', 0) == 0 ? ": " + rest.substr(1) : rest);
}

DeckLoad parse(const std::string& text, const std::string& baseDir, const std::string& deckPath) {
    DeckLoad out = readDocument<DeckLoad>(
        text, "deck",
        {{"steps", kMaxDeckSteps, "steps (the most a deck may have)"},
         {"steps[].reveal", kMaxRevealStages, "reveal stages (the most a step may have)"},
         {"steps[].scene.keys", kMaxKeys, "keys (the most a scene may have)"}},
        [&](const json& root, DeckLoad& d) { d.deck = readDeck(root, baseDir, deckPath); });
    out.error = stepNamed(out.error);
    return out;
}

// The cursor brought inside the deck (an empty deck has only {0, 0}).
DeckCursor clamped(const Deck& d, DeckCursor c) {
    if (d.steps.empty()) return {};
    c.step = std::clamp(c.step, 0, int(d.steps.size()) - 1);
    c.stage = std::clamp(c.stage, 0, d.steps[size_t(c.step)].stageCount() - 1);
    return c;
}

bool moveTo(DeckCursor& c, DeckCursor to) {
    const bool moved = !(to == c);
    c = to;
    return moved;
}

} // namespace

DeckLoad parseDeck(const std::string& jsonText, const std::string& baseDir) {
    return parse(jsonText, baseDir, "");
}

DeckLoad loadDeckFile(const std::string& path) {
    return loadDocumentFile<DeckLoad>(
        path, [&](const std::string& bytes) { return parse(bytes, folderOf(path), path); });
}

bool next(const Deck& d, DeckCursor& c) {
    DeckCursor to = clamped(d, c);
    if (d.steps.empty()) return moveTo(c, to);
    if (to.stage + 1 < d.steps[size_t(to.step)].stageCount())
        ++to.stage;
    else if (to.step + 1 < int(d.steps.size()))
        to = {to.step + 1, 0};
    return moveTo(c, to);
}

bool back(const Deck& d, DeckCursor& c) {
    DeckCursor to = clamped(d, c);
    if (to.stage > 0)
        --to.stage;
    else if (to.step > 0)
        to = {to.step - 1, d.steps[size_t(to.step - 1)].stageCount() - 1};
    return moveTo(c, to);
}

bool first(const Deck&, DeckCursor& c) {
    return moveTo(c, {});
}

bool last(const Deck& d, DeckCursor& c) {
    if (d.steps.empty()) return moveTo(c, {});
    return moveTo(c, {int(d.steps.size()) - 1, d.steps.back().stageCount() - 1});
}

bool jumpTo(const Deck& d, DeckCursor& c, int stepNumber) {
    return moveTo(c, clamped(d, {stepNumber - 1, 0}));
}

void applyStage(const RevealStage& r, DeckView& v) {
    addViews(v.scene.views, r.show);
    for (Method m : r.methods)
        if (std::find(v.scene.methods.begin(), v.scene.methods.end(), m) == v.scene.methods.end())
            v.scene.methods.push_back(m);
    if (r.tab) v.tab = *r.tab;
    if (r.homeworkAnswer) v.homeworkAnswer = *r.homeworkAnswer;
    if (r.caption) v.caption = *r.caption;
    if (r.numbers) v.scene.band = *r.numbers;
    applyPlay(r.play, v.scene);
}

SlideText slideText(const DeckView& v) {
    // While the step has reveals still to come the counter says how many, so that the presenter
    // sees from the screen whether the next click reveals more or goes on to the next step. In
    // words: a dot or ring a stage was too small to see at the counter's size.
    std::string counter = v.counter;
    if (const int left = v.stageCount - 1 - v.cursor.stage; left > 0)
        counter += " \u00B7 " + std::to_string(left) + " more"; // a middle dot between
    return {v.title, counter, v.caption, false};
}

DeckView deckViewAt(const Deck& d, DeckCursor c) {
    DeckView v;
    v.cursor = clamped(d, c);
    v.counter = std::to_string(d.steps.empty() ? 0 : v.cursor.step + 1) + " / " +
                std::to_string(d.steps.size());
    if (d.steps.empty()) return v;
    const DeckStep& s = d.steps[size_t(v.cursor.step)];
    v.scene = s.scene;
    v.tab = s.tab;
    v.homeworkAnswer = s.homeworkAnswer;
    v.title = s.title;
    v.section = s.section;
    v.caption = s.caption;
    v.stageCount = s.stageCount();
    for (int i = 0; i < v.cursor.stage; ++i)
        applyStage(s.reveal[size_t(i)], v);
    return v;
}

std::vector<DeckCursor> allCursors(const Deck& d) {
    std::vector<DeckCursor> out;
    for (size_t i = 0; i < d.steps.size(); ++i)
        for (int k = 0; k < d.steps[i].stageCount(); ++k)
            out.push_back({int(i), k});
    return out;
}

size_t cursorCount(const Deck& d) {
    size_t n = 0;
    for (const DeckStep& s : d.steps)
        n += size_t(s.stageCount());
    return n;
}

const DeckView* DeckWalk::next() {
    if (deck_.steps.empty() || at_.step >= int(deck_.steps.size())) return nullptr;
    const DeckStep& s = deck_.steps[size_t(at_.step)];
    if (at_.stage >= 0 && at_.stage + 1 < s.stageCount()) {
        applyStage(s.reveal[size_t(at_.stage)], view_);
        ++at_.stage;
        view_.cursor = at_;
        return &view_;
    }
    at_ = {at_.stage < 0 ? 0 : at_.step + 1, 0};
    if (at_.step >= int(deck_.steps.size())) return nullptr;
    view_ = deckViewAt(deck_, at_);
    return &view_;
}

std::optional<ReadoutsTab> readoutsTabNamed(const std::string& name) {
    for (ReadoutsTab t : kReadoutsTabs)
        if (name == readoutsTabName(t)) return t;
    return std::nullopt;
}

const char* readoutsTabName(ReadoutsTab t) {
    return t == ReadoutsTab::Live          ? "live"
           : t == ReadoutsTab::Equivalence ? "equivalence"
                                           : "homework";
}

std::vector<std::string> deckInputFiles(const Deck& deck) {
    std::vector<std::string> files;
    std::set<std::string> seen;
    for (const DeckStep& step : deck.steps)
        for (const std::string* f : {&step.scenePath, &step.scene.modelPath})
            if (!f->empty() && seen.insert(*f).second) files.push_back(*f);
    return files;
}

} // namespace slerpviz
