// The strict JSON reading of the scene file (scene_io.cpp), shared with the files written in the
// same style (the lesson deck, deck.cpp): one parse that refuses duplicate keys, the format and
// version check, unknown fields refused, typed values read, and every failure thrown as a
// FieldError whose message starts with the field's path ("keys[1].quat: zero-length quaternion").
#pragma once

#include "scene.hpp"
#include "scene_io.hpp"

#include "io/files.hpp"
#include "io/quote.hpp"

#include <nlohmann/json.hpp>

#include <initializer_list>
#include <set>
#include <string>
#include <utility>

namespace slerpviz::strict {

using nlohmann::json;

// Thrown by the readers below with the field path; the loaders turn it into their error and exit
// code (65 bad content; 66 when a file the document names cannot be read).
struct FieldError {
    std::string message;
    int exitCode = 65;
};

[[noreturn]] void fail(const std::string& where, const std::string& what);
void check(const std::string& where, const std::string& problem); // fail() unless problem is empty

// An array the document may hold at most `max` elements of: path as JSON paths are written, an
// array's index as [] ("keys", "steps[].reveal"); what its elements are called ("keys").
struct ArrayLimit {
    const char* path;
    size_t max;
    const char* what;
};

// Parses text into root, refusing duplicate keys, nesting deeper than kMaxJsonDepth and arrays
// longer than their limit, all before the document is built. Empty on success; otherwise the
// message ("invalid JSON: parse error at line 3, column 5: …", "keys[1].time: duplicate key
// (given twice)", "keys: more than 100000 keys (the most a scene may have)").
std::string parseJson(const std::string& text, json& root,
                      std::initializer_list<ArrayLimit> limits = {});

// root must be an object whose "format" is `format` and "version" is `version`.
void checkFormat(const json& root, const char* format, int version);

// A string as JSON writes it, clipped to ~80 characters ("abc"); a value as a message shows it
// (numbers and short strings as JSON, arrays and objects by their type, never dumped).
std::string jsonString(const std::string& v);
std::string shown(const json& j);

double number(const json& j, const std::string& where);
bool boolean(const json& j, const std::string& where);
std::string string(const json& j, const std::string& where);
const json& object(const json& j, const std::string& where);
void rejectUnknown(const json& obj, const std::set<std::string>& known, const std::string& where);
Method method(const json& j, const std::string& where);   // a method name, as in "methods"
PlayChange play(const json& j, const std::string& where); // a "play" object

// A string field that names one of a few values: its value, or fail() listing the names
// ('expected "once", "loop" or "pingpong", got "bounce"').
template <class E>
E choice(const json& j, const std::string& where,
         std::initializer_list<std::pair<const char*, E>> options) {
    const std::string v = string(j, where);
    std::string names;
    size_t i = 0;
    for (const auto& [name, value] : options) {
        if (v == name) return value;
        if (i > 0) names += i + 1 == options.size() ? " or " : ", ";
        names += '"';
        names += name;
        names += '"';
        ++i;
    }
    fail(where, "expected " + names + ", got " + jsonString(v));
}

// The scene document at root (format, version and every field), as parseScene reads it; room
// (when given) says which room settings the document set.
SceneState readScene(const json& root, RoomFields* room = nullptr);

// The loaders' frame, for a result with ok, error and exitCode (SceneLoad, DeckLoad): parse
// text strictly (within limits), then read(root, result), which fills the result or throws
// FieldError.
template <class Result, class Read>
Result readDocument(const std::string& text, const char* what,
                    std::initializer_list<ArrayLimit> limits, Read read) {
    Result out;
    out.exitCode = 65;
    json root;
    out.error = parseJson(text, root, limits);
    if (!out.error.empty()) return out;
    try {
        read(root, out);
    } catch (const FieldError& e) {
        out.error = e.message;
        out.exitCode = e.exitCode;
        return out;
    } catch (const json::exception& e) {
        out.error = std::string(what) + ": " + e.what();
        return out;
    }
    out.ok = true;
    out.exitCode = 0;
    return out;
}

// parse(bytes) of the file at path, read with readInputFile (66 when it cannot be); an error is
// prefixed with the path ("lesson.json: keys[1].quat: zero-length quaternion").
template <class Result, class Parse> Result loadDocumentFile(const std::string& path, Parse parse) {
    Result out;
    const InputFile in = readInputFile(path);
    if (!in.ok) {
        out.error = in.error;
        out.exitCode = in.exitCode;
        return out;
    }
    out = parse(in.bytes);
    if (!out.ok) out.error = shownPath(path) + ": " + out.error; // quoted if hostile
    return out;
}

} // namespace slerpviz::strict
