// The JSON Schemas in assets/schema/ against the loaders (scene_io.cpp, deck.cpp). Two checks:
// - tests/schema/: every file in good/ loads, every file in bad/ and loader_only/ is refused with
//   the message in its .error file (tests/schema/validate.py checks the schema's side of the same
//   folders: it refuses bad/ and accepts good/ and loader_only/, the rules a schema cannot say);
// - probes derived from the schemas themselves: every bound, enum, const, required field,
//   boolean and closed object the schema states is checked against the loader at and just past
//   the edge, so a range changed in one and not the other fails here. Fields added to a schema
//   are probed without a change to this test.
#include "scene/deck.hpp"
#include "scene/scene_io.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace slerpviz {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

const fs::path kSource = SLERPVIZ_SOURCE_DIR;

std::string readText(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    EXPECT_TRUE(in) << "cannot read " << p;
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

// scene_*.json and deck_*.json: which loader a test file is for.
bool isDeck(const fs::path& p) {
    return p.filename().string().rfind("deck_", 0) == 0;
}

struct Loaded {
    bool ok;
    int exitCode;
    std::string error;
};

Loaded loadFile(const fs::path& p, bool deck) {
    if (deck) {
        const DeckLoad l = loadDeckFile(p.string());
        return {l.ok, l.exitCode, l.error};
    }
    const SceneLoad l = loadSceneFile(p.string());
    return {l.ok, l.exitCode, l.error};
}

std::vector<fs::path> jsonFiles(const fs::path& dir) {
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().extension() == ".json") out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}

TEST(SchemaAgreement, LoaderAcceptsEveryGoodFileAndEveryShippedLesson) {
    std::vector<fs::path> files = jsonFiles(kSource / "tests/schema/good");
    ASSERT_GE(files.size(), 4u);
    for (const fs::path& p : jsonFiles(kSource / "assets/lessons"))
        files.push_back(p);
    for (const fs::path& p : files) {
        const bool deck = json::parse(readText(p)).value("format", "") == "slerpviz-deck";
        const Loaded l = loadFile(p, deck);
        EXPECT_TRUE(l.ok) << p << ": " << l.error;
    }
}

TEST(SchemaAgreement, LoaderRefusesEveryBadFileWithItsMessage) {
    size_t n = 0;
    for (const char* dir : {"tests/schema/bad", "tests/schema/loader_only"}) {
        for (const fs::path& p : jsonFiles(kSource / dir)) {
            fs::path expectPath = p;
            expectPath.replace_extension(".error");
            std::string expected = readText(expectPath);
            while (!expected.empty() && (expected.back() == '\n' || expected.back() == '\r'))
                expected.pop_back();
            ASSERT_FALSE(expected.empty()) << expectPath << " names no message";
            const Loaded l = loadFile(p, isDeck(p));
            EXPECT_FALSE(l.ok) << p << " was accepted";
            EXPECT_TRUE(l.exitCode == 65 || l.exitCode == 66) << p << ": exit " << l.exitCode;
            EXPECT_NE(l.error.find(expected), std::string::npos)
                << p << " gave \"" << l.error << "\", expected \"" << expected << "\"";
            ++n;
        }
    }
    EXPECT_GE(n, 90u);
}

// --- Probes derived from the schema --------------------------------------------------------

struct Schemas {
    std::map<std::string, json> files; // "scene.schema.json" -> its document
    const json& file(const std::string& name) {
        auto it = files.find(name);
        if (it == files.end())
            it = files.emplace(name, json::parse(readText(kSource / "assets/schema" / name))).first;
        return it->second;
    }
};

struct Prober {
    Schemas& schemas;
    json base; // a valid document
    std::function<Loaded(const json&)> load;
    int probes = 0;

    // The last named (non-index) token of a pointer: the loader's message names that field.
    static std::string fieldName(const json::json_pointer& ptr) {
        std::string name;
        std::stringstream ss(ptr.to_string());
        std::string t;
        while (std::getline(ss, t, '/'))
            if (!t.empty() && t.find_first_not_of("0123456789") != std::string::npos) name = t;
        return name;
    }

    void expect(const json::json_pointer& ptr, const json& value, bool accepted) {
        json doc = base;
        doc[ptr] = value;
        check(doc, ptr, value.dump(), accepted);
    }

    void check(const json& doc, const json::json_pointer& ptr, const std::string& what,
               bool accepted) {
        ++probes;
        const Loaded l = load(doc);
        if (accepted) {
            EXPECT_TRUE(l.ok) << ptr.to_string() << " = " << what
                              << ": the schema allows it, the loader says " << l.error;
        } else {
            EXPECT_FALSE(l.ok) << ptr.to_string() << " = " << what
                               << ": the schema refuses it, the loader takes it";
            EXPECT_NE(l.error.find(fieldName(ptr)), std::string::npos)
                << ptr.to_string() << " = " << what << ": refused for another reason: " << l.error;
        }
    }

    // node's "$ref" target: "#/$defs/x" in root, or "other.schema.json[#/...]".
    std::pair<const json*, const json*> target(const std::string& ref, const json& root) {
        const size_t hash = ref.find('#');
        const std::string fileName = ref.substr(0, hash);
        const json& r = fileName.empty() ? root : schemas.file(fileName);
        if (hash == std::string::npos) return {&r, &r};
        return {&r.at(json::json_pointer(ref.substr(hash + 1))), &r};
    }

    void walk(const json& node, const json& root, const json::json_pointer& ptr, bool onlyAccept) {
        if (node.contains("$ref")) {
            const std::string ref = node["$ref"];
            // A whole document (a deck step's inline scene) is probed on its own.
            if (ref.find('#') == std::string::npos) return;
            const auto [t, r] = target(ref, root);
            walk(*t, *r, ptr, onlyAccept);
        }
        // Inside anyOf the values past one alternative's edge may be another's: accept only.
        if (node.contains("anyOf"))
            for (const json& alt : node["anyOf"])
                walk(alt, root, ptr, true);
        leaf(node, ptr, onlyAccept);
        const bool exists = ptr.empty() || base.contains(ptr);
        if (node.contains("properties"))
            for (const auto& [k, sub] : node["properties"].items()) {
                // Key times must also increase from key to key: tests/schema/bad covers keys.
                if (ptr.empty() && k == "keys") continue;
                walk(sub, root, ptr / k, onlyAccept);
            }
        if (node.contains("items") && node["items"].is_object())
            walk(node["items"], root, ptr / 0, onlyAccept);
        if (onlyAccept) return;
        if (node.contains("additionalProperties") && node["additionalProperties"] == false)
            expect(ptr / "unknown_field_probe", 0, false);
        if (node.contains("required") && exists)
            for (const json& key : node["required"]) {
                const std::string k = key.get<std::string>();
                json doc = base;
                doc[ptr].erase(k);
                check(doc, ptr / k, "(removed)", false);
            }
        if (node.value("minProperties", 0) == 1) expect(ptr, json::object(), false);
        if (node.value("minItems", 0) == 1) expect(ptr, json::array(), false);
        if (node.contains("maxItems") && exists && base[ptr].is_array() && !base[ptr].empty())
            maxItems(ptr, node["maxItems"], [&](size_t) { return base[ptr][0]; });
    }

    // Past an array's maxItems. A long one (the limits on keys, steps, stages) is counted as the
    // JSON is parsed, before its items are read: n + 1 zeros must be refused saying "more than
    // n", which holds the loader's limit to the schema's exactly (and costs the test nothing:
    // n valid steps took 58 s under ASan; the loads at the limits are tested apart). A short one
    // (a quaternion's 4): n items of item(i) load, n + 1 are refused naming the array.
    void maxItems(const json::json_pointer& ptr, size_t n,
                  const std::function<json(size_t)>& item) {
        json doc = base;
        json& a = doc[ptr];
        a = json::array();
        if (n > 16) {
            a = json(std::vector<int>(n + 1, 0));
            ++probes;
            const Loaded l = load(doc);
            EXPECT_FALSE(l.ok) << ptr.to_string() << ": " << n + 1 << " items taken";
            EXPECT_NE(l.error.find(fieldName(ptr) + ": more than " + std::to_string(n) + " "),
                      std::string::npos)
                << ptr.to_string() << ": the schema's maxItems is " << n << ", the loader says "
                << l.error;
            return;
        }
        for (size_t i = 0; i < n; ++i)
            a.push_back(item(i));
        check(doc, ptr, std::to_string(n) + " items", true);
        a.push_back(item(n));
        check(doc, ptr, std::to_string(n + 1) + " items", false);
    }

    void leaf(const json& node, const json::json_pointer& ptr, bool onlyAccept) {
        if (ptr.empty()) return;
        if (node.contains("const")) {
            const json& c = node["const"];
            expect(ptr, c, true);
            if (!onlyAccept)
                expect(ptr,
                       c.is_string() ? json(c.get<std::string>() + "x") : json(c.get<double>() + 1),
                       false);
        }
        if (node.contains("enum"))
            for (const json& v : node["enum"]) {
                expect(ptr, v, true);
                if (!onlyAccept && v.is_string()) expect(ptr, v.get<std::string>() + "x", false);
            }
        const std::string type = node.value("type", "");
        if (type == "boolean") {
            expect(ptr, true, true);
            expect(ptr, false, true);
            if (!onlyAccept) expect(ptr, 1, false);
        }
        // (Not inside anyOf: a deck step's scene path "x" is a string of the right length, but
        // the loader then reads the file it names.)
        if (node.contains("minLength") && !onlyAccept) {
            const size_t n = node["minLength"];
            expect(ptr, std::string(n, 'x'), true);
            if (n > 0) expect(ptr, std::string(n - 1, 'x'), false);
        }
        if (type != "number" && type != "integer") return;
        const bool integer = type == "integer";
        const double inf = std::numeric_limits<double>::infinity();
        auto edge = [&](const char* key, bool upper, bool exclusive) {
            if (!node.contains(key)) return;
            const double b = node[key];
            const double inside = exclusive ? std::nextafter(b, upper ? -inf : inf) : b;
            const double outside = exclusive ? b
                                   : integer ? b + (upper ? 1 : -1)
                                             : std::nextafter(b, upper ? inf : -inf);
            if (integer)
                expect(ptr, std::llround(inside), true);
            else
                expect(ptr, inside, true);
            if (onlyAccept) return;
            if (integer)
                expect(ptr, std::llround(outside), false);
            else
                expect(ptr, outside, false);
        };
        edge("minimum", false, false);
        edge("maximum", true, false);
        edge("exclusiveMinimum", false, true);
        edge("exclusiveMaximum", true, true);
    }
};

json minimalScene() {
    return json::parse(R"({"format": "slerpviz-scene", "version": 1,
        "keys": [{"time": 0, "quat": [1, 0, 0, 0]},
                 {"time": 1, "axis": [0, 0, 1], "angle_deg": 90}]})");
}

TEST(SchemaAgreement, SceneSchemasBoundsEnumsAndFieldsAreTheLoaders) {
    Schemas schemas;
    // With a motion: its fields are probed inside a whole one (a file, and one of every and
    // tolerance_deg, which the walk does not reach: their oneOf is probed in tests/schema/).
    json base = minimalScene();
    base["motion"] = {{"file", "walk.bvh"}, {"every", 4}};
    Prober p{schemas, base, [](const json& d) {
                 const SceneLoad l = parseScene(d.dump());
                 return Loaded{l.ok, l.exitCode, l.error};
             }};
    ASSERT_TRUE(p.load(p.base).ok);
    const json& root = schemas.file("scene.schema.json");
    p.walk(root, root, json::json_pointer(), false);
    EXPECT_GE(p.probes, 100); // the walk reached the fields (measured: 104)
    // The walk leaves keys out (times must increase): their count, with times 10 ms apart.
    p.maxItems(json::json_pointer("/keys"), root["properties"]["keys"]["maxItems"], [](size_t i) {
        return json{{"time", 0.01 * double(i)}, {"quat", {1, 0, 0, 0}}};
    });
}

TEST(SchemaAgreement, DeckSchemasBoundsEnumsAndFieldsAreTheLoaders) {
    Schemas schemas;
    json deck = {
        {"format", "slerpviz-deck"},
        {"version", 1},
        {"steps",
         {{{"title", "one"}, {"scene", minimalScene()}, {"reveal", {{{"tab", "live"}}}}}}}};
    Prober p{schemas, deck, [](const json& d) {
                 const DeckLoad l = parseDeck(d.dump(), "");
                 return Loaded{l.ok, l.exitCode, l.error};
             }};
    ASSERT_TRUE(p.load(p.base).ok);
    const json& root = schemas.file("deck.schema.json");
    p.walk(root, root, json::json_pointer(), false);
    EXPECT_GE(p.probes, 80); // measured: 94
}

} // namespace
} // namespace slerpviz
