// `slerpviz sample`: the sampled curve of one or more methods as CSV, for students' spreadsheets
// and for course staff's own checks. Columns: h, method, w, x, y, z, angle_from_p, omega.
#include "cli_common.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"

#include "io/files.hpp"
#include "scene/csv_export.hpp"
#include "scene/scene_io.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>

namespace slerpviz {

int runSampleCommand(int argc, char** argv) {
    CLI::App app{std::string("Sample interpolation curves as CSV: h, method, w, x, y, z, angle from p (rad), "
                             "omega (rad per unit h); for a sequence time (s), ..., angle from the first "
                             "key (rad), omega (rad/s).\n") + kRotationFormsHelp,
                 "slerpviz sample"};
    std::string pText = "1,0,0,0", qText = "0,0,1@90", out, scenePath;
    std::vector<std::string> methodNames;
    int steps = 100;
    bool shortest = false, asGiven = false;
    app.add_option("--p", pText, "start rotation p (default 1,0,0,0)");
    app.add_option("--q", qText, "end rotation q (default 0,0,1@90)");
    app.add_option("--method", methodNames,
                   "method, repeatable: lerp (raw, not normalised), nlerp, slerp, euler "
                   "(Euler-angle lerp, XYZ), form1..form5 (the lecture's forms); default slerp");
    app.add_option("--steps", steps, "number of intervals over h in [0,1] (1..1000000)");
    auto* sh = app.add_flag("--shortest", shortest, "take the short arc (flip q if p.q < 0; default)");
    app.add_flag("--as-given", asGiven, "use q as given (long way round when p.q < 0)")->excludes(sh);
    app.add_option("--scene", scenePath, "scene file: its keys (a sequence) and methods");
    app.add_option("--out", out, "output CSV file, or - for standard output")->required();

    if (int rc = parseCli(app, argc, argv); rc >= 0) return rc;
    if (steps < 1 || steps > 1000000) return fail("sample", kExitUsage, "--steps must be in 1..1000000");

    setActivity("reading the scene");
    SceneState scene;
    bool haveScene = false;
    if (!scenePath.empty()) {
        SceneLoad load = loadSceneFile(scenePath);
        if (!load.ok) return fail("sample", load.exitCode, load.error);
        scene = load.state;
        haveScene = true;
    }
    std::vector<Method> methods;
    if (std::string err; !parseMethodFlags(methodNames, methods, err)) return fail("sample", kExitUsage, err);
    if (methods.empty()) methods = haveScene ? scene.methods : std::vector<Method>{Method::Slerp};
    InterpOptions opt = haveScene ? scene.interpOptions() : InterpOptions{};
    if (asGiven) opt.path = Path::AsGiven;
    if (shortest) opt.path = Path::Shortest;

    if (std::string e = outputClobbersInput(out, {scenePath}); !e.empty()) return fail("sample", kExitUsage, e);

    // The CSV writer is shared with the window's export button (scene/csv_export.hpp); rows go
    // to the file as they are made, and it replaces the target only once all were written.
    setActivity("writing the CSV");
    OutputFile file(out);
    if (!file.ok()) return fail("sample", kExitCantCreate, file.error());
    const CsvSink sink = [&](std::string_view piece) { return file.write(piece); };
    if (haveScene && !scene.isTwoKey()) {
        writeSequenceCsv(sink, scene, methods, steps, opt);
    } else {
        Quatd p, q;
        if (haveScene) {
            p = scene.p();
            q = scene.q();
        } else {
            std::string err;
            if (!parseRotationFlag("sample", "--p", pText, p, err)) return fail("sample", kExitDataErr, err);
            if (!parseRotationFlag("sample", "--q", qText, q, err)) return fail("sample", kExitDataErr, err);
        }
        writePairCsv(sink, p, q, methods, steps, opt);
    }
    if (std::string err = file.commit(); !err.empty()) return fail("sample", kExitCantCreate, err);
    return kExitOk;
}

} // namespace slerpviz
