// The motion forms of `report` and `sample` (--motion FILE), and `export`: keyframe reduction of
// a BVH or glTF motion against its captured frames (motion_command.cpp).
#pragma once

namespace slerpviz {

// True when --motion (or --motion=FILE) is among the arguments: report and sample hand over.
bool motionFlagGiven(int argc, char** argv);
int runMotionReportCommand(int argc, char** argv);
int runMotionSampleCommand(int argc, char** argv);
// `slerpviz export`: the reduced motion as glTF or BVH.
int runMotionExportCommand(int argc, char** argv);

} // namespace slerpviz
