// The motion forms of `report` and `sample` (--motion FILE), and `export`: keyframe reduction of
// a BVH or glTF motion against its captured frames (motion_command.cpp).
#pragma once

#include "scene/scene.hpp"

#include <string>

namespace slerpviz {

// True when --motion (or --motion=FILE) is among the arguments: report and sample hand over.
bool motionFlagGiven(int argc, char** argv);
int runMotionReportCommand(int argc, char** argv);
int runMotionSampleCommand(int argc, char** argv);
// `slerpviz export`: the reduced motion as glTF or BVH.
int runMotionExportCommand(int argc, char** argv);
// A scene file's "motion" (report --scene, sample --scene): the same report and CSV.
int reportSceneMotion(const SceneState::Motion& motion, bool asJson, const std::string& out);
int sampleSceneMotion(const SceneState::Motion& motion, const std::string& out);

} // namespace slerpviz
