// The sampled curves as CSV: the one writer behind `slerpviz sample` and the window's "export
// CSV" button, so that both give the same bytes for the same scene. Pure: no GL, no ImGui.
//
// Two keys: header h,method,w,x,y,z,angle_from_p,omega; steps + 1 rows per method over h in
// [0, 1]. A sequence (more than two keys): header time,method,w,x,y,z,angle_from_first,omega,
// omega in rad/s one-sided at the keys, method "squad" (one curve) when the scene asks for SQUAD.
#pragma once

#include "scene.hpp"

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace slerpviz {

// Takes the CSV piece by piece as rows are made (a million-row file is never one string);
// returns false to stop (a write failed), and the writer then returns false too.
using CsvSink = std::function<bool(std::string_view)>;

bool writePairCsv(const CsvSink& sink, const Quatd& p, const Quatd& q,
                  const std::vector<Method>& methods, int steps, const InterpOptions& opt);
bool writeSequenceCsv(const CsvSink& sink, const SceneState& scene,
                      const std::vector<Method>& methods, int steps, const InterpOptions& opt);
bool writeSceneCsv(const CsvSink& sink, const SceneState& scene, int steps);
// The window's export: the CSV of the scene as its saved file reads back, byte for byte what
// `slerpviz sample --scene <saved file>` writes. Keys edited in the window (arcball, key editor)
// are unit only to an ulp or two; the file keeps 17 digits and the loader normalises, and the
// finite-difference omega turns those ulps into ~1e-10 (77 of 101 values differed).
bool writeSavedSceneCsv(const CsvSink& sink, const SceneState& scene, int steps);

// The same CSV as one string (tests, small exports).

// Two keys p, q: every method over h in [0, 1], steps >= 1 intervals.
std::string pairCsv(const Quatd& p, const Quatd& q, const std::vector<Method>& methods,
                    int steps, const InterpOptions& opt);

// A sequence with the scene's kind and sign alignment; opt is the per-segment path option.
std::string sequenceCsv(const SceneState& scene, const std::vector<Method>& methods, int steps,
                        const InterpOptions& opt);

// What `slerpviz sample --scene FILE --steps N` writes for this scene with its own methods and
// path option: sequenceCsv for a sequence, pairCsv of its p and q otherwise.
std::string sceneCsv(const SceneState& scene, int steps);

} // namespace slerpviz
