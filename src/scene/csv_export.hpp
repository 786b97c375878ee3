// The sampled curves as CSV: the one writer behind `slerpviz sample` and the window's "export
// CSV" button, so that both give the same bytes for the same scene. Pure: no GL, no ImGui.
//
// Two keys: header h,method,w,x,y,z,angle_from_p,omega; steps + 1 rows per method over h in
// [0, 1]. A sequence (more than two keys): header time,method,w,x,y,z,angle_from_first,omega,
// omega in rad/s one-sided at the keys, method "squad" (one curve) when the scene asks for SQUAD.
#pragma once

#include "scene.hpp"

#include <string>
#include <vector>

namespace slerpviz {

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
