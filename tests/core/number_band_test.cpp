// The band of numbers (scene/number_band.hpp): one table that names every readout once, the
// rows printed from readoutNumbers() (the panels' and `report`'s numbers), and a deck step's
// "numbers" read against that table, with a clear refusal (65) for a name it does not hold.
#include "test_support.hpp"

#include "core/measures.hpp"
#include "scene/deck.hpp"
#include "scene/number_band.hpp"
#include "scene/readout_numbers.hpp"
#include "scene/scene_io.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <set>

namespace slerpviz::test {
namespace {

using nlohmann::json;

const std::string kLessons = std::string(SLERPVIZ_SOURCE_DIR) + "/assets/lessons";
constexpr int kReadoutCount = int(Readout::Arcs) + 1;

std::string fixed2(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", v);
    return buf;
}

// The value pieces of a row, in order.
std::vector<std::string> values(const BandRow& row) {
    std::vector<std::string> out;
    for (const BandPiece& p : row)
        if (p.kind == BandPiece::Value) out.push_back(p.text);
    return out;
}

TEST(ReadoutTable, NamesEveryReadoutOnceAndFindsItByName) {
    std::set<std::string> names;
    for (int i = 0; i < kReadoutCount; ++i) {
        const Readout r = Readout(i);
        int rows = 0;
        for (const ReadoutInfo& info : readoutTable()) rows += info.readout == r;
        EXPECT_EQ(rows, 1) << i;
        EXPECT_EQ(readoutInfo(r).readout, r) << i;
        EXPECT_TRUE(names.insert(readoutInfo(r).name).second) << readoutInfo(r).name;
        EXPECT_EQ(readoutNamed(readoutInfo(r).name), r) << readoutInfo(r).name;
    }
    EXPECT_EQ(readoutTable().size(), size_t(kReadoutCount));
    EXPECT_FALSE(readoutNamed("Kappa")); // names are exact: "Omega" and "omega" differ
}

TEST(ReadoutTable, ListRefusesAnUnknownOrEmptyNameWithTheNames) {
    std::string err;
    const auto ok = readoutsFromList("omega, kappa", err);
    ASSERT_TRUE(ok) << err;
    EXPECT_EQ(*ok, (std::vector<Readout>{Readout::Speed, Readout::Kappa}));
    EXPECT_FALSE(readoutsFromList("omega,kapa", err));
    EXPECT_NE(err.find("unknown readout \"kapa\""), std::string::npos) << err;
    EXPECT_NE(err.find(readoutNameList()), std::string::npos) << err;
    EXPECT_FALSE(readoutsFromList("omega,", err));
    EXPECT_NE(err.find("empty"), std::string::npos) << err;
}

TEST(BandRows, PrintTheReadoutNumbersInTheMethodsOrder) {
    SceneState s; // SLERP and NLERP over the default 170 degree turn
    s.band = {Readout::Speed, Readout::SpeedRatio, Readout::Kappa, Readout::Arc};
    const ReadoutNumbers n = readoutNumbers(s);
    const std::vector<BandRow> rows = bandRows(s);
    ASSERT_EQ(rows.size(), 4u);
    for (size_t r = 0; r < 3; ++r) {
        const std::vector<std::string> v = values(rows[r]);
        ASSERT_EQ(v.size(), n.methods.size()) << r;
        for (size_t k = 0; k < v.size(); ++k) {
            const MethodNumbers& m = n.methods[k];
            const double x = r == 0 ? m.omega : r == 1 ? *m.omegaMaxOverMin : *m.curvature;
            EXPECT_EQ(v[k], std::string(shortMethodLabel(m.method)) + " " + fixed2(x)) << r;
        }
        // Each value in its method's colour, a dot between two.
        EXPECT_EQ(rows[r][1].method, Method::Slerp);
        EXPECT_EQ(rows[r][2].kind, BandPiece::Separator);
    }
    char arc[32];
    std::snprintf(arc, sizeof arc, "%.1f\xC2\xB0", n.twoKey->omega * 180.0 / M_PI);
    EXPECT_EQ(values(rows[3]), std::vector<std::string>{arc});
    // NLERP's ratio is the lecture's "1.84 times its slowest at 170 degrees".
    EXPECT_EQ(values(rows[1])[1], "NLERP 1.84");
}

TEST(BandRows, Form5DepartsSaysWhyAndItsCurvatureIsRootTwo) {
    const SceneLoad l = loadSceneFile(kLessons + "/form5_departs.json");
    ASSERT_TRUE(l.ok) << l.error;
    SceneState s = l.state;
    s.band = {Readout::Form5, Readout::Form5Kappa};
    const std::vector<BandRow> rows = bandRows(s);
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_NE(values(rows[0])[0].find("pq \xE2\x89\xA0 qp"), std::string::npos) << values(rows[0])[0];
    EXPECT_EQ(values(rows[1]), std::vector<std::string>{fixed2(std::sqrt(2.0))});
}

TEST(BandRows, ASequenceShowsOnlyWhatItHas) {
    const SceneLoad l = loadSceneFile(kLessons + "/piecewise_slerp_jumps.json");
    ASSERT_TRUE(l.ok) << l.error;
    SceneState s = l.state;
    s.band = {Readout::Kappa, Readout::Speed, Readout::Symmetry};
    const std::vector<BandRow> rows = bandRows(s);
    ASSERT_EQ(rows.size(), 1u); // kappa and symmetry are about p and q
    EXPECT_EQ(rows[0][0].text, "\xCF\x89 [deg/s]");
    EXPECT_EQ(defaultBand(s), std::vector<Readout>{Readout::Speed});
}

json deckWith(const json& step) {
    return {{"format", "slerpviz-deck"}, {"version", 1}, {"steps", {step}}};
}
json twoKeyStep() {
    return {{"title", "one"},
            {"scene",
             {{"format", "slerpviz-scene"},
              {"version", 1},
              {"keys",
               {{{"time", 0}, {"quat", {1, 0, 0, 0}}},
                {{"time", 1}, {"axis", {0, 0, 1}}, {"angle_deg", 90}}}}}}};
}

TEST(DeckNumbers, AStepAndItsStagesNameTheBand) {
    json step = twoKeyStep();
    step["numbers"] = {"omega", "kappa"};
    step["reveal"] = {{{"caption", "more"}}, {{"numbers", {"symmetry"}}}, {{"numbers", json::array()}}};
    const DeckLoad d = parseDeck(deckWith(step).dump(), "");
    ASSERT_TRUE(d.ok) << d.error;
    const std::vector<Readout> first{Readout::Speed, Readout::Kappa};
    EXPECT_EQ(deckViewAt(d.deck, {0, 0}).scene.band, first);
    EXPECT_EQ(deckViewAt(d.deck, {0, 1}).scene.band, first); // a stage without numbers keeps them
    EXPECT_EQ(deckViewAt(d.deck, {0, 2}).scene.band, std::vector<Readout>{Readout::Symmetry});
    EXPECT_TRUE(deckViewAt(d.deck, {0, 3}).scene.band.empty());
}

TEST(DeckNumbers, AnUnknownNameOrOneAboutTwoKeysOnASequenceIsRefused) {
    json step = twoKeyStep();
    step["numbers"] = {"omega", "kapa"};
    DeckLoad d = parseDeck(deckWith(step).dump(), "");
    EXPECT_FALSE(d.ok);
    EXPECT_EQ(d.exitCode, 65);
    EXPECT_NE(d.error.find("step 1 (\"one\"): numbers[1]: unknown readout \"kapa\" (h, cos_Omega"),
              std::string::npos)
        << d.error;

    step = twoKeyStep();
    step["scene"]["keys"].push_back({{"time", 2}, {"axis", {1, 0, 0}}, {"angle_deg", 90}});
    step["reveal"] = {{{"numbers", {"omega", "omega_ratio"}}}};
    d = parseDeck(deckWith(step).dump(), "");
    EXPECT_EQ(d.exitCode, 65);
    EXPECT_NE(d.error.find("reveal[0].numbers[1]: \"omega_ratio\" is about two keys p and q; this "
                           "step's scene has 3 keys"),
              std::string::npos)
        << d.error;

    step = twoKeyStep();
    step["numbers"] = "omega";
    d = parseDeck(deckWith(step).dump(), "");
    EXPECT_EQ(d.exitCode, 65);
    EXPECT_NE(d.error.find("numbers: expected an array of readout names"), std::string::npos) << d.error;
}

} // namespace
} // namespace slerpviz::test
