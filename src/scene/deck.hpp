// The lesson deck (issue 12, "Lesson mode"): an ordered list of steps, each a scene with a title,
// a caption, the views and panels shown, and reveal stages that a presenter's clicker walks
// through ("predict, then reveal"). One JSON file (format "slerpviz-deck", version 1; documented
// in README), read as strictly as a scene file. GL-free and ImGui-free: the window and
// `render --deck` ask deckViewAt() what to show at a DeckCursor and draw it.
#pragma once

#include "scene.hpp"
#include "scene_io.hpp"

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace slerpviz {

inline constexpr const char* kDeckFormat = "slerpviz-deck";
inline constexpr int kDeckVersion = 1;
inline constexpr int kMaxCaptionLines = 2; // a caption sits under the title on a projector
// A caption's line, in characters (code points): at the smallest size a caption is drawn
// (layout.hpp's kMinCaptionPx, 14 px at 720 px; ~0.55 em a character) 100 characters fill 770
// px, which a 4:3 picture leaves at UI scale 1; a longer line would wrap onto more lines than
// a step's band holds. The lecture's longest is 69.
inline constexpr size_t kMaxCaptionLineChars = 100;
// A step's notes (the presenter screen's, never projected), in characters (code points): a page
// of what to say, not a script; the lecture's longest is under 300.
inline constexpr size_t kMaxNotesChars = 2000;
// A deck's limits (README: Lesson decks), refused (65) before the cost: steps and a step's reveal
// stages as the file is parsed, keys as the steps' scenes are read. A lecture has tens of steps
// and a few stages a step; 10^5 steps load in ~2 s. The keys of all the steps' scenes together:
// each step holds its own scene, so 10^5 steps naming one 10^5-key file would be 10^10 keys.
inline constexpr size_t kMaxDeckSteps = 100000;
inline constexpr size_t kMaxRevealStages = 100;
inline constexpr size_t kMaxDeckKeys = 1000000;

// The readouts panel's tabs, in the panel's order (ReadoutsTab::Live is tab 0).
enum class ReadoutsTab { Live, Equivalence, Homework };
inline constexpr std::array<ReadoutsTab, 3> kReadoutsTabs{
    ReadoutsTab::Live, ReadoutsTab::Equivalence, ReadoutsTab::Homework};

// What one reveal stage changes, on top of the step and the stages before it. Every field that is
// not set (an empty list, nullopt) leaves that part alone.
struct RevealStage {
    ViewSet show{false, false, false, false, false}; // views turned on (the true members)
    std::vector<Method> methods; // added after the shown ones, when not shown yet
    std::optional<ReadoutsTab> tab;
    std::optional<bool> homeworkAnswer;
    std::optional<std::string> caption; // replaces the caption
    PlayChange play;
    std::optional<std::vector<Readout>> numbers; // replaces the band of numbers (number_band.hpp)
};

struct DeckStep {
    std::string title;   // one line
    std::string section; // the lecture part it belongs to ("Motivation"); may be empty
    std::string caption; // at most kMaxCaptionLines lines; may be empty
    std::string notes;   // the teacher's, on the presenter screen only; any lines; may be empty
    // The step's scene with the step's own "show", "play" and "numbers" (scene.band) applied:
    // what stage 0 shows.
    SceneState scene;
    std::string scenePath; // the scene file as resolved against the deck's folder; empty: inline
    ReadoutsTab tab = ReadoutsTab::Live;
    bool homeworkAnswer = false;
    std::vector<RevealStage> reveal;

    int stageCount() const { return int(reveal.size()) + 1; } // stage 0: nothing revealed yet
};

struct Deck {
    std::string title;           // may be empty
    std::vector<DeckStep> steps; // at least one
};

struct DeckLoad {
    bool ok = false;
    Deck deck;
    // e.g. 'deck.json: step 3 ("q vs -q"): reveal[1].show: unknown view "grahp" (object, ...)'
    std::string error;
    int exitCode = 0; // 0 ok, 65 bad content, 66 a missing or unreadable deck or scene file
};

// The files a deck reads besides itself: each step's scene file and model, once each, in step
// order. No output may be one of these (render --deck, the window's --screenshot and "save").
std::vector<std::string> deckInputFiles(const Deck& deck);

// Scene paths in the text are resolved against baseDir ("" or "." : the working directory).
DeckLoad parseDeck(const std::string& jsonText, const std::string& baseDir);
// Reads the file with readInputFile; scene paths are relative to the file's folder.
DeckLoad loadDeckFile(const std::string& path);

// A position in a deck: step (0-based) and stage (0 .. the step's stageCount() - 1; stage k
// shows the step with its first k reveal stages applied).
struct DeckCursor {
    int step = 0;
    int stage = 0;
    bool operator==(const DeckCursor&) const = default;
};

// The clicker. Each returns whether the cursor moved; at either end it stays put. A cursor outside
// the deck is first brought inside it.
bool next(const Deck& d, DeckCursor& c);  // the next stage, or the next step's stage 0
bool back(const Deck& d, DeckCursor& c);  // the previous stage, or the previous step's last stage
bool first(const Deck& d, DeckCursor& c); // step 1, stage 0
bool last(const Deck& d, DeckCursor& c);  // the last step's last stage
// Step `stepNumber` (1-based, as the counter shows it), stage 0; a number outside 1 .. the step
// count is clamped to the nearest step.
bool jumpTo(const Deck& d, DeckCursor& c, int stepNumber);

// What the window shows at a cursor.
struct DeckView {
    SceneState scene; // the step's scene with the revealed stages' views, methods and play applied
    ReadoutsTab tab = ReadoutsTab::Live;
    bool homeworkAnswer = false;
    std::string title, section, caption;
    std::string counter; // "3 / 14": the step's number and the step count
    DeckCursor cursor;   // where it is (clamped into the deck)
    int stageCount = 1;  // of this step
};

// The band of a view's step (title, counter, caption) as the window and `render --deck` draw it.
// Its counter is the view's, followed by the number of reveals still to come in the step, if
// any ("3 / 12 · 2 more").
SlideText slideText(const DeckView& v);

// Always starts from the step's own scene (DeckStep::scene), so a step is shown the same however
// it was reached; edits made while in a step are the caller's to keep or drop.
DeckView deckViewAt(const Deck& d, DeckCursor c);
// One stage's changes applied to a view (what next() adds within a step). The caller who keeps
// the students' edits in a step applies only the new stage to its own copy.
void applyStage(const RevealStage& r, DeckView& v);

// Every (step, stage) in order, first to last.
std::vector<DeckCursor> allCursors(const Deck& d);
// How many there are: the sum of the steps' stage counts.
size_t cursorCount(const Deck& d);

// Every (step, stage)'s view in order, first to last, each made from the one before: a step's
// stage k is its stage k - 1 with reveal[k - 1] applied, so a walk costs one applyStage a stage
// (deckViewAt(d, c) for each cursor would replay a step's stages from 0 each time: quadratic in
// a step's stages). `render --deck` writes one image for each.
class DeckWalk {
public:
    explicit DeckWalk(const Deck& d) : deck_(d) {}
    // The next view (the first at the first call), or nullptr after the last; valid until the
    // next call. Each equals deckViewAt(d, its cursor).
    const DeckView* next();

private:
    const Deck& deck_;
    DeckCursor at_{0, -1}; // the view's cursor; stage -1: none yet
    DeckView view_;
};

// "live", "equivalence" or "homework", as the deck file and `--tab` name them.
const char* readoutsTabName(ReadoutsTab t);
// The tab of that name (the flags' --tab); nullopt for any other.
std::optional<ReadoutsTab> readoutsTabNamed(const std::string& name);

} // namespace slerpviz
