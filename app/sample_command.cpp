// `slerpviz sample`: the sampled curve of one or more methods as CSV, for students' spreadsheets
// and for course staff's own checks. Columns: h, method, w, x, y, z, angle_from_p, omega.
#include "cli_common.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "motion_command.hpp"
#include "scene_flags.hpp"

#include "io/files.hpp"
#include "io/output_file.hpp"
#include "scene/csv_export.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>

namespace slerpviz {

int runSampleCommand(int argc, char** argv) {
    if (motionFlagGiven(argc, argv)) return runMotionSampleCommand(argc, argv); // a motion's joint
    constexpr const char* kCmd = "sample";
    CLI::App app{
        std::string(
            "Sample interpolation curves as CSV: h, method, w, x, y, z, angle from p (rad), "
            "omega (rad per unit h); a scene with more than two keys is sampled as a sequence: "
            "time (s), ..., angle from the first key (rad), omega (rad/s). With --motion FILE: one "
            "joint of a BVH or glTF motion, captured and rebuilt ('slerpviz sample --motion FILE "
            "--help').\n") +
            kRotationFormsHelp,
        "slerpviz sample"};
    SceneFlags f;
    addSceneFlags(app, f, {.h = false});
    std::string out;
    int steps = 100;
    app.add_option("--steps", steps,
                   "number of intervals over the h range, 1 to 1000000 (default 100)");
    app.add_option("--out", out, "output CSV file, or - for standard output")->required();

    if (int rc = parseCli(app, argc, argv); rc >= 0) return rc;
    if (int rc = checkSceneFlags(kCmd, app, f); rc >= 0) return rc;
    if (steps < 1 || steps > 1000000)
        return fail(kCmd, kExitUsage, "--steps must be in 1..1000000");
    SceneState scene;
    if (int rc = buildScene(kCmd, app, f, scene); rc >= 0) return rc;
    if (std::string e = outputClobbersInput(out, {f.scenePath}); !e.empty())
        return fail(kCmd, kExitUsage, e);
    if (scene.motion) return sampleSceneMotion(*scene.motion, out); // the scene's motion

    // The CSV writer is shared with the window's export button (scene/csv_export.hpp); rows go
    // to the file as they are made, and it replaces the target only once all were written.
    setActivity("writing the CSV");
    OutputFile file(out);
    if (!file.ok()) return fail(kCmd, kExitCantCreate, file.error());
    const CsvSink sink = [&](std::string_view piece) { return file.write(piece); };
    if (scene.isTwoKey())
        writePairCsv(sink, scene.p(), scene.q(), scene.methods, steps, scene.interpOptions());
    else
        writeSequenceCsv(sink, scene, scene.methods, steps, scene.interpOptions());
    if (std::string err = file.commit(); !err.empty()) return fail(kCmd, kExitCantCreate, err);
    return kExitOk;
}

} // namespace slerpviz
