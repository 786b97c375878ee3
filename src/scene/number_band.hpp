// The presenter's band of numbers (issue 24): the few numbers a lesson step is about, drawn large
// across the picture so that the back row of a lecture room reads them ("ω SLERP 2.97 · NLERP
// 3.41"). One table of readouts says each one's name (a deck step's "numbers", --numbers), what
// it shows, and whether it needs two keys; bandRows() computes and prints them from the scene
// with readoutNumbers(), the numbers the panels and `slerpviz report` show. The renderer lays the
// rows out (layout.hpp) and draws them in the methods' colours. GL-free, ImGui-free.
#pragma once

#include "scene.hpp"

#include <optional>
#include <string>
#include <vector>

namespace slerpviz {

struct ReadoutInfo {
    Readout readout;
    const char* name;  // in decks and flags: "omega"
    const char* shows; // what it shows, for the README, the help and messages
    bool twoKeys;      // about p and q: a sequence has no such number
};
// Every readout, in the order the README lists them.
const std::vector<ReadoutInfo>& readoutTable();
const ReadoutInfo& readoutInfo(Readout r);
std::optional<Readout> readoutNamed(const std::string& name);
// "h, cos_Omega, Omega, ..." for messages and the help.
std::string readoutNameList();
// A comma-separated list ("omega,kappa") as --numbers takes it; nullopt with the reason in error
// for an unknown or empty name.
std::optional<std::vector<Readout>> readoutsFromList(const std::string& commaList,
                                                     std::string& error);

// What the band shows outside a deck (N, --numbers default): the shown methods' omega, its
// max/min and kappa for two keys; a sequence's omega at t.
std::vector<Readout> defaultBand(const SceneState& s);

// One piece of a band's row: its label ("ω"), a value ("SLERP 2.97", coloured as its method) or
// the dot between two values. A row wraps only before a value.
struct BandPiece {
    enum Kind { Label, Value, Separator };
    std::string text;
    Kind kind = Value;
    std::optional<Method> method; // a value of that method: drawn in its colour
    bool operator==(const BandPiece&) const = default;
};
using BandRow = std::vector<BandPiece>;
// The rows of s.band, one a readout in its order; those that need two keys are left out for a
// sequence. Empty when the band is.
std::vector<BandRow> bandRows(const SceneState& s);

} // namespace slerpviz
