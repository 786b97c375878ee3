// `slerpviz render`: the scene drawn with no display (EGL, or OSMesa) into a PNG or JPEG, an
// image sequence, or a GIF/MP4/WebM through ffmpeg. The same SceneState, renderer and panels as
// the window.
//
// Exit codes: 0 ok; 64 bad flags (unknown method, bad --size, an extension that is no format,
// --frames without a numbered name); 65 bad rotation, h, scene or model content; 66 scene or
// model file missing; 69 no GL context, or no ffmpeg on the PATH for a video (or none with a
// WebM encoder for .webm: a service the command needs is unavailable);
// 70 a shader failed to build or another renderer error; 73 cannot write the output (or ffmpeg
// failed to encode it).
#include "cli_common.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "frame_pattern.hpp"
#include "output/program_pipe.hpp"
#include "output_format.hpp"
#include "progress.hpp"
#include "scene_flags.hpp"

#include "context/context.hpp"
#include "headless/frame_sequence.hpp"
#include "headless/imgui_overlay.hpp"
#include "output/frame_writer.hpp"
#include "output/image_file.hpp"
#include "render/font_lookup.hpp"
#include "render/offscreen.hpp"
#include "render/renderer.hpp"
#include "scene/deck.hpp"
#include "scene/scene_io.hpp"

#include <CLI/CLI.hpp>

#include "io/data_dir.hpp"
#include "io/files.hpp"
#include "io/quote.hpp"
#include "scene/scene_rules.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace slerpviz {
namespace {

constexpr const char* kCmd = "render";
// An image's --size: 16x16 to 8192x8192 (268 MB a frame in memory).
constexpr SizeRule kImageSize{"image", 16, 16, 8192, 1280, 720, ""};
// Multisample counts a context offers (llvmpipe: 4; GPUs 2, 4, 8); 0 is off.
constexpr int kMsaaChoices[] = {0, 2, 4, 8};
constexpr const char* kMsaaList = "0 (off), 2, 4 or 8";

bool onPath(const std::string& program) {
    const char* path = std::getenv("PATH");
    if (!path) return false;
    std::string p(path);
    size_t start = 0;
    while (start <= p.size()) {
        const size_t end = p.find(':', start);
        const std::string dir =
            p.substr(start, end == std::string::npos ? std::string::npos : end - start);
        if (!dir.empty() && ::access((dir + "/" + program).c_str(), X_OK) == 0) return true;
        if (end == std::string::npos) break;
        start = end + 1;
    }
    return false;
}

// Everything a frame needs, made once and reused across a sequence.
struct Session {
    std::unique_ptr<HeadlessContext> context;
    std::unique_ptr<Renderer> renderer;
    std::unique_ptr<OffscreenTarget> target;
    std::unique_ptr<HeadlessUi> ui;
    std::optional<FrameSequence> frames; // each frame redrawn and read back where it changed
};

// Seconds spent in each phase, printed with SLERPVIZ_TIMING=1 (for the benchmark figures).
struct Timing {
    FrameSequence::Phases drawing;
    double encode = 0, write = 0, wait = 0;
    bool toFfmpeg = false; // write: time spent writing frames into ffmpeg's pipe
};
double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

void printTiming(const Session& s, Timing& t, double wallSec) {
    t.drawing = s.frames->phases();
    const FrameSequence::Phases& d = t.drawing;
    if (!std::getenv("SLERPVIZ_TIMING") || d.frames == 0) return;
    const double k = 1000.0 / d.frames;
    std::fprintf(stderr,
                 "slerpviz render: %d frames, ms per frame: build %.2f, draw %.2f, resolve %.2f, "
                 "read %.2f, ",
                 d.frames, d.build * k, d.draw * k, d.resolve * k, d.read * k);
    if (t.toFfmpeg)
        std::fprintf(stderr, "handed to ffmpeg %.2f; wall %.2f\n", t.write * k, wallSec * k);
    else
        std::fprintf(
            stderr,
            "png encode %.2f, file write %.2f (encode and write on worker threads), drawing thread "
            "waited %.2f; wall %.2f\n",
            t.encode * k, t.write * k, t.wait * k, wallSec * k);
    std::fprintf(stderr,
                 "slerpviz render: %d of %d frames redrawn in part, %.1f %% of their pixels\n",
                 d.partialFrames, d.frames,
                 d.partialFrames ? 100.0 * d.partialShare / d.partialFrames : 0.0);
}

// The first line of a child's standard error that reports a problem, clipped; empty if none.
std::string firstErrorLine(const std::string& err) {
    std::istringstream lines(err);
    for (std::string line; std::getline(lines, line);) {
        std::string lower = line;
        for (char& c : lower)
            c = char(std::tolower(static_cast<unsigned char>(c)));
        if (lower.find("error") != std::string::npos ||
            lower.find("no space") != std::string::npos ||
            lower.find("invalid") != std::string::npos || lower.find("failed") != std::string::npos)
            return clipped(line, 160);
    }
    return {};
}

// ffprobe's count of the video packets (= frames) in a file; -1 when it cannot tell.
long long probeFrameCount(const std::string& absPath) {
    const ProgramRun r = runProgram({"ffprobe", "-v", "error", "-count_packets", "-select_streams",
                                     "v:0", "-show_entries", "stream=nb_read_packets", "-of",
                                     "csv=p=0", "file:" + absPath});
    if (r.exitCode != 0) return -1;
    char* end = nullptr;
    const long long n = std::strtoll(r.out.c_str(), &end, 10);
    return end == r.out.c_str() ? -1 : n;
}

// The WebM encoder this ffmpeg has: VP9's (libvpx-vp9), else VP8's (libvpx); empty for none.
std::string webmEncoder() {
    const ProgramRun r = runProgram({"ffmpeg", "-hide_banner", "-nostdin", "-encoders"});
    if (r.exitCode != 0) return {};
    std::string found;
    std::istringstream lines(r.out);
    // Lines such as " V....D libvpx-vp9   libvpx VP9 (codec vp9)": flags, name, description.
    for (std::string line; std::getline(lines, line);) {
        std::istringstream words(line);
        std::string flags, name;
        words >> flags >> name;
        if (flags.size() == 6 && flags[0] == 'V' && name == "libvpx-vp9") return name;
        if (flags.size() == 6 && flags[0] == 'V' && name == "libvpx") found = name;
    }
    return found;
}

// Before any frame is drawn: the programs a video needs. The exit code (message printed), -1 when
// all are there; *webm gets the WebM encoder's name.
int checkVideoTools(OutputFormat format, const std::string& out, std::string* webm) {
    for (const char* tool : {"ffmpeg", "ffprobe"})
        if (!onPath(tool))
            return fail(kCmd, kExitUnavailable,
                        "writing " + quotedValue(out) + " needs " + tool +
                            " on the PATH (Debian: ffmpeg), or render numbered frames with "
                            "--out frame_{04}.png");
    if (format == OutputFormat::Webm) {
        *webm = webmEncoder();
        if (webm->empty())
            return fail(kCmd, kExitUnavailable,
                        "writing " + quotedValue(out) +
                            " needs an ffmpeg with a VP9 or VP8 encoder " +
                            "(libvpx); this one has neither: use .mp4 or .gif");
    }
    return -1;
}

// ffmpeg's command line: raw frames on standard input, the video into descriptor 3.
std::vector<std::string> ffmpegArgs(int width, int height, OutputFormat format,
                                    const std::string& webm) {
    // clang-format off
    std::vector<std::string> args{"ffmpeg", "-nostdin", "-y", "-loglevel", "error",
                                  "-f", "rawvideo", "-pix_fmt", "rgb0",
                                  "-s", std::to_string(width) + "x" + std::to_string(height),
                                  "-framerate", "30", "-i", "pipe:0"};
    // clang-format on
    const char* even = "vflip,pad=ceil(iw/2)*2:ceil(ih/2)*2"; // yuv420p: even sides
    if (format == OutputFormat::Gif)
        args.insert(args.end(),
                    {"-vf", "vflip,split[a][b];[a]palettegen[p];[b][p]paletteuse", "-f", "gif"});
    else if (format == OutputFormat::Mp4)
        args.insert(args.end(), {"-vf", even, "-pix_fmt", "yuv420p", "-f", "mp4"});
    else // WebM: constant quality; "realtime" and cpu-used 8, or VP9 takes seconds a frame
        args.insert(args.end(), {"-vf", even, "-pix_fmt", "yuv420p", "-c:v", webm, "-deadline",
                                 "realtime", "-cpu-used", "8", "-b:v",
                                 webm == "libvpx" ? "4M" : "0", "-crf", "20", "-f", "webm"});
    // The temporary by its descriptor, not its name: if a signal removes the name while ffmpeg
    // starts, ffmpeg cannot create it again (and "file:" keeps any name from being a protocol).
    args.push_back("file:/proc/self/fd/3");
    return args;
}

// The checked video in the scratch file copied into the device or FIFO, a piece at a time.
// Returns an exit code, -1 when copied (or as far as the target took it).
int copyIntoTarget(const std::string& encoded, OutputFile& file) {
    const int fd = ::open(encoded.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0)
        return fail(kCmd, kExitCantCreate,
                    encoded + ": cannot read back (" + std::strerror(errno) + ")");
    std::vector<char> buf(1 << 20);
    for (ssize_t n; (n = ::read(fd, buf.data(), buf.size())) != 0;) {
        if (n < 0 && errno == EINTR) continue;
        if (n < 0 || !file.write(std::string_view(buf.data(), size_t(n)))) break;
    }
    ::close(fd);
    return -1;
}

// Videos: the frames go to ffmpeg raw, through a pipe (GL's bottom-up rows: ffmpeg flips
// them; rgb0: the fourth byte ignored). ffmpeg writes the OutputFile's temporary (by an absolute
// "file:" name, so that neither a leading '-' nor a "proto:" prefix in the user's name is read as
// an option or a protocol); only when ffmpeg exited 0, reported no error and ffprobe counts every
// frame in the result does it replace the target. A device or FIFO target gets the checked video
// copied into it from a scratch file. Returns the exit code (messages printed).
int renderVideo(Session& s, SceneState& scene, int width, int height, int frames,
                const std::function<double(int)>& hAt, const std::string& out, OutputFormat format,
                const std::string& webm, Progress& progress, Timing& timing) {
    OutputFile file(out);
    if (!file.ok()) return fail(kCmd, kExitCantCreate, file.error());
    std::optional<ScratchFile> scratch; // for a device or FIFO target: ffmpeg needs a seekable file
    if (file.direct()) {
        scratch.emplace("slerpviz-video");
        if (!scratch->ok()) return fail(kCmd, kExitCantCreate, scratch->error());
    }
    const std::string encoded =
        std::filesystem::absolute(scratch ? scratch->path() : file.tempPath()).string();
    const std::vector<std::string> args = ffmpegArgs(width, height, format, webm);
    ProgramPipe ffmpeg;
    if (std::string e = ffmpeg.start(args, -1, scratch ? scratch->descriptor() : file.descriptor());
        !e.empty())
        return fail(kCmd, kExitUnavailable, e);
    timing.toFfmpeg = true;
    Image img;
    bool fed = true;
    for (int i = 0; i < frames && fed; ++i) {
        scene.h = hAt(i);
        s.frames->renderInto(scene, img); // a RenderError: the OutputFiles clean up
        const double w0 = now();
        fed = ffmpeg.write(img.rgba.data(), img.rgba.size());
        timing.write += now() - w0;
        progress.frameDone();
    }
    const int rc = ffmpeg.finish();
    const std::string said = firstErrorLine(ffmpeg.errorOutput());
    const std::string what = "ffmpeg failed to encode " + quotedValue(out);
    if (ffmpeg.stalled())
        return fail(kCmd, kExitCantCreate,
                    what + ": it stopped reading frames for " +
                        std::to_string(int(ProgramPipe::stallSeconds())) + " s and was stopped");
    if (!fed || rc != 0 || !said.empty())
        return fail(kCmd, kExitCantCreate,
                    what + " (exit " + std::to_string(rc) + ")" +
                        (said.empty() ? "" : ": " + said));
    const long long got = probeFrameCount(encoded);
    if (got != frames)
        return fail(kCmd, kExitCantCreate,
                    what + ": the result holds " +
                        (got < 0
                             ? std::string("no readable video")
                             : std::to_string(got) + " of " + std::to_string(frames) + " frames"));
    if (scratch)
        if (int copied = copyIntoTarget(encoded, file); copied >= 0) return copied;
    if (std::string e = file.commit(); !e.empty()) return fail(kCmd, kExitCantCreate, e);
    return kExitOk;
}

// ---- the flags
// -----------------------------------------------------------------------------------

struct RenderOptions {
    SceneFlags scene; // --scene, --p, --q, ..., --size, --theme (scene_flags.hpp)
    std::string out, backendName = "auto", modelPath, deckPath, graphName;
    double duration = 0.0, yaw = 0, pitch = 0, distance = 0;
    int frames = 0, ticks = 20, msaa = 4, encodeThreads = 0;
    bool noUi = false, showProgress = false;
};

void addRenderFlags(CLI::App& app, RenderOptions& o) {
    addSceneFlags(app, o.scene, {.h = true, .size = &kImageSize});
    app.add_option("--out", o.out,
                   "output: an image (" + outputFormatList(false) +
                       "), a numbered image pattern with "
                       "--frames or --deck (frame_{04}.png, frame_%04d.png), a video (.gif, .mp4, "
                       ".webm), or - (one PNG on standard output); the format follows the "
                       "extension")
        ->required();
    app.add_option("--frames", o.frames,
                   "render N frames (1 to 100000) over the whole h range into a numbered --out "
                   "or a video (default for a video: 60)");
    app.add_flag("--progress", o.showProgress,
                 "frames done, frames a second and the time left on stderr, also when "
                 "it is not a terminal (on a terminal they are shown unless --quiet)");
    app.add_option("--ticks", o.ticks, "equal-h tick marks on each trace (0 to 1000; 0: none)");
    app.add_option("--duration", o.duration,
                   "seconds for h from 0 to 1: graph in deg/s (0: rad per unit h)");
    app.add_option("--yaw", o.yaw, "camera yaw about +z, degrees");
    app.add_option("--pitch", o.pitch, "camera pitch, degrees");
    app.add_option("--distance", o.distance, "camera distance from the origin");
    app.add_flag("--no-ui", o.noUi, "leave out the ImGui panels (the graph and its labels stay)");
    app.add_option("--graph", o.graphName,
                   "what the graph plots: omega (angular speed), progress (the angle from p "
                   "as a share of the whole; two keys) or both side by side")
        ->check(CLI::IsMember({"omega", "progress", "both"}));
    app.add_option("--msaa", o.msaa,
                   std::string("multisample antialiasing, samples a pixel: ") + kMsaaList +
                       "; the context may offer fewer (llvmpipe: 4). Default 4, but 0 for --frames "
                       "on a software rasteriser such as llvmpipe (lines, dots and text are smooth "
                       "without it; 4 samples make each frame ~2.5x as slow there)");
    app.add_option("--encode-threads", o.encodeThreads,
                   "--frames with image output: threads encoding frames while the "
                   "next is drawn, 1 to 64 (default: the cores less one, at least 1)");
    app.add_option("--backend", o.backendName,
                   std::string("headless context: ") + headlessBackendsHelp());
    app.add_option("--model", o.modelPath, "OBJ model to rotate instead of the default airplane");
    app.add_option("--deck", o.deckPath,
                   "lesson deck (JSON): one image per step and reveal stage, as the window "
                   "shows them; --out numbered from 1 (slides/step_{02}.png)");
}

// What the flags ask for, checked, and what follows from them: the scene (or the deck's slides),
// the output's form and every frame's name.
struct RenderPlan {
    RenderOptions o;
    HeadlessBackend backend = HeadlessBackend::Auto;
    OutputFormat format{};
    bool video = false;
    std::optional<FramePattern> pattern; // a numbered --out
    std::optional<Deck> deck;
    SceneState scene;
    int firstNumber = 0;                        // slides count from 1, as the deck's "1 / 14" does
    bool numberedFrames = false;                // frames > 0 into a numbered --out
    std::vector<std::filesystem::path> folders; // a numbered --out's folders, made before drawing
    std::string webm;                           // the WebM encoder, for .webm

    std::string frameName(int i) const {
        return numberedFrames ? pattern->at(i + firstNumber) : o.out;
    }
};

// Flags that need no GL, in the order they are reported: every usage error before a file is
// read. Returns an exit code, -1 when they hold.
int checkRenderFlags(const CLI::App& app, RenderPlan& plan) {
    RenderOptions& o = plan.o;
    if (int rc = checkSceneFlags(kCmd, app, o.scene); rc >= 0) return rc;
    const auto backend = parseHeadlessBackend(o.backendName);
    if (!backend)
        return fail(kCmd, kExitUsage,
                    "--backend " + quotedValue(o.backendName) + ": expected auto, egl or osmesa");
    if (!headlessBackendBuilt(*backend))
        return fail(kCmd, kExitUnavailable, std::string("--backend osmesa: ") + kOsMesaNotBuilt);
    plan.backend = *backend;
    if (std::string e = outputFormatOf("--out", o.out, true, plan.format); !e.empty())
        return fail(kCmd, kExitUsage, e);
    plan.video = isVideo(plan.format);
    std::string patternError;
    if (!plan.video) plan.pattern = parseFramePattern(o.out, patternError);
    if (!patternError.empty())
        return fail(kCmd, kExitUsage, "--out " + quotedValue(o.out) + ": " + patternError);
    const bool framesGiven = app.count("--frames") > 0;
    if (o.out == "-" && framesGiven)
        return fail(
            kCmd, kExitUsage,
            "--out - (standard output) takes one PNG; --frames needs a numbered --out or a video");
    if (framesGiven && (o.frames < 1 || o.frames > 100000))
        return fail(kCmd, kExitUsage, "--frames must be in 1..100000");
    if (framesGiven && !plan.video && !plan.pattern)
        return fail(kCmd, kExitUsage,
                    "--frames needs a numbered --out such as frame_{04}.png or frame_%04d.png "
                    "(or a .gif, .mp4 or .webm)");
    if (plan.video && !framesGiven) o.frames = 60;
    if (std::find(std::begin(kMsaaChoices), std::end(kMsaaChoices), o.msaa) ==
        std::end(kMsaaChoices))
        return fail(kCmd, kExitUsage,
                    "--msaa " + std::to_string(o.msaa) + ": expected " + kMsaaList);
    if (app.count("--encode-threads") && (o.encodeThreads < 1 || o.encodeThreads > 64))
        return fail(kCmd, kExitUsage, "--encode-threads must be in 1..64");
    if (app.count("--ticks"))
        if (const std::string e = checkTicks(o.ticks); !e.empty())
            return fail(kCmd, kExitUsage, "--ticks " + e); // the scene file's rule
    if (o.deckPath.empty()) return -1;
    // A deck is its own lesson: the flags that would edit one scene do not apply to it.
    const char* lesson = lessonFlagGiven(app);
    if (!lesson) lesson = framesGiven ? "--frames" : app.count("--graph") ? "--graph" : nullptr;
    // Each step's scene has its camera and its stills no duration: these would be ignored.
    for (const char* f : {"--yaw", "--pitch", "--distance", "--duration"})
        if (!lesson && app.count(f)) lesson = f;
    if (lesson)
        return fail(kCmd, kExitUsage, std::string("--deck and ") + lesson + " do not go together");
    if (!plan.pattern)
        return fail(kCmd, kExitUsage,
                    "--deck needs a numbered --out such as slides/step_{02}.png (one image a "
                    "step and stage)");
    return -1;
}

// The scene: the scene flags, then render's own (--ticks, the camera, --graph, --model), checked
// by the scene file's rules under the flags' names. Returns an exit code, -1 when it is made.
int buildRenderScene(const CLI::App& app, RenderPlan& plan) {
    const RenderOptions& o = plan.o;
    SceneState& scene = plan.scene;
    if (int rc = buildScene(kCmd, app, o.scene, scene); rc >= 0) return rc;
    if (app.count("--ticks")) scene.ticks = o.ticks;
    const std::pair<const char*, std::string> checks[] = {
        {"--duration", app.count("--duration") ? checkDuration(o.duration) : ""},
        {"--yaw", app.count("--yaw") ? checkYaw(o.yaw) : ""},
        {"--pitch", app.count("--pitch") ? checkPitch(o.pitch) : ""},
        {"--distance", app.count("--distance") ? checkDistance(o.distance) : ""}};
    for (const auto& [flag, problem] : checks)
        if (!problem.empty()) return fail(kCmd, kExitUsage, std::string(flag) + " " + problem); // a flag: usage
    if (app.count("--duration")) scene.durationSec = o.duration;
    if (app.count("--yaw")) scene.camera.yawDeg = o.yaw;
    if (app.count("--pitch")) scene.camera.pitchDeg = o.pitch;
    if (app.count("--distance")) scene.camera.distance = o.distance;
    if (o.noUi) scene.showUi = false;
    if (!o.graphName.empty())
        scene.graphMode = o.graphName == "progress" ? GraphMode::Progress
                          : o.graphName == "both"   ? GraphMode::Both
                                                    : GraphMode::Omega;
    if (!o.modelPath.empty()) scene.modelPath = o.modelPath;
    return -1;
}

// A deck's slide: the view's scene with its band and the room's flags applied.
SceneState slideScene(const CLI::App& app, const RenderOptions& o, const DeckView& v) {
    SceneState sc = v.scene;
    sc.slide = slideText(v);
    applyRoomFlags(o.scene, sc);
    if (o.noUi) sc.showUi = false;
    if (app.count("--ticks")) sc.ticks = o.ticks;
    if (!o.modelPath.empty()) sc.modelPath = o.modelPath;
    return sc;
}

// --deck: one image a step and stage; the scene becomes the first slide. The slides themselves
// are made one at a time as they are drawn (DeckWalk), never all held. Returns an exit code, -1
// when done (or no deck).
int buildSlides(const CLI::App& app, RenderPlan& plan) {
    const RenderOptions& o = plan.o;
    if (!plan.deck) return -1;
    const size_t slides = cursorCount(*plan.deck); // bounded by the deck's limits (deck.hpp)
    plan.scene = slideScene(app, o, *DeckWalk(*plan.deck).next());
    plan.scene.showUi = !o.noUi;
    plan.o.frames = int(slides);
    return -1;
}

// The deck (read before the scene, as the messages' order has it), the scene and the slides.
int buildLesson(const CLI::App& app, RenderPlan& plan) {
    if (!plan.o.deckPath.empty()) {
        setActivity("reading the deck");
        DeckLoad load = loadDeckFile(plan.o.deckPath);
        if (!load.ok) return fail(kCmd, load.exitCode, load.error);
        plan.deck = std::move(load.deck);
    }
    if (int rc = buildRenderScene(app, plan); rc >= 0) return rc;
    return buildSlides(app, plan);
}

// No output may be an input: checked for every frame's name before anything is drawn. A numbered
// pattern's folders are listed, to be made (README's frames/f_{04}.png needs no mkdir first); a
// video's programs are looked for. Returns an exit code, -1 when all is well.
int planOutputs(RenderPlan& plan) {
    const RenderOptions& o = plan.o;
    std::vector<std::string> inputs{o.scene.scenePath, plan.scene.modelPath, o.deckPath};
    if (plan.deck)
        for (std::string& f : deckInputFiles(*plan.deck)) inputs.push_back(std::move(f));
    // Each input's file by its identity, once: a frame's name is then one stat and one look-up,
    // where asking outputClobbersInput of every input for every frame was frames x steps stats
    // (10,000 steps naming a scene: 4 min 20 s before the first slide).
    std::map<std::pair<dev_t, ino_t>, std::string> inputFiles;
    for (const std::string& in : inputs) {
        struct stat st {};
        if (!in.empty() && ::stat(in.c_str(), &st) == 0)
            inputFiles.emplace(std::make_pair(st.st_dev, st.st_ino), in);
    }
    plan.firstNumber = plan.deck ? 1 : 0;
    plan.numberedFrames = o.frames > 0 && !plan.video;
    for (int i = 0; i < (plan.numberedFrames ? o.frames : 1); ++i) {
        const std::string name = plan.frameName(i);
        struct stat st {};
        if (name != "-" && ::stat(name.c_str(), &st) == 0)
            if (auto it = inputFiles.find({st.st_dev, st.st_ino}); it != inputFiles.end())
                if (std::string e = outputClobbersInput(name, {it->second}); !e.empty())
                    return fail(kCmd, kExitUsage, e);
        const std::filesystem::path folder = std::filesystem::path(name).parent_path();
        if (plan.numberedFrames && !folder.empty() &&
            (plan.folders.empty() || plan.folders.back() != folder))
            plan.folders.push_back(folder);
    }
    if (plan.video)
        if (int rc = checkVideoTools(plan.format, o.out, &plan.webm); rc >= 0) return rc;
    return -1;
}

// The model file a scene shows: its own, else the default.
std::string modelFileOf(const SceneState& scene) {
    return scene.modelPath.empty() ? defaultModelPath() : scene.modelPath;
}

// The model read, and a deck's steps' other models checked (each step shows its own: one that
// is not a valid OBJ is refused before any slide is written), then the output's folders made.
// Returns an exit code, -1 when both are done.
int readModelAndMakeFolders(const RenderPlan& plan, ModelLoad& model) {
    setActivity("reading the model");
    auto refused = [](const ModelLoad& m, const std::string& step) {
        return fail(kCmd, m.failure == ModelFailure::Missing ? kExitNoInput : kExitDataErr,
                    step + m.error);
    };
    model = loadObjModel(modelFileOf(plan.scene));
    if (!model.ok) return refused(model, "");
    std::set<std::string> checked{modelFileOf(plan.scene)};
    for (size_t i = 0; plan.deck && plan.o.modelPath.empty() && i < plan.deck->steps.size(); ++i) {
        const DeckStep& step = plan.deck->steps[i];
        if (!checked.insert(modelFileOf(step.scene)).second) continue;
        if (const ModelLoad m = loadObjModel(modelFileOf(step.scene)); !m.ok)
            return refused(m, shownPath(plan.o.deckPath) + ": step " + std::to_string(i + 1) +
                                  " (\"" + clipped(step.title) + "\"): ");
    }
    for (const std::filesystem::path& folder : plan.folders) {
        std::error_code ec;
        std::filesystem::create_directories(folder, ec);
        if (ec)
            return fail(kCmd, kExitCantCreate,
                        "cannot create the folder " + quotedValue(folder.string()) + ": " +
                            ec.message());
    }
    return -1;
}

// ---- drawing
// -------------------------------------------------------------------------------------

// The font and the headless context. Returns an exit code, -1 when the context is made.
int openContext(const RenderPlan& plan, Session& s) {
    setActivity("setting up the renderer");
    if (const FontChoice& font = defaultFont(); font.path.empty())
        return fail(kCmd, kExitUnavailable, font.problem);
    ContextResult ctx = createHeadlessContext(plan.backend);
    if (!ctx.context)
        return fail(kCmd, kExitUnavailable, "no headless GL 3.3 context: " + ctx.error);
    s.context = std::move(ctx.context);
    if (std::getenv("SLERPVIZ_VERBOSE"))
        std::fprintf(stderr, "slerpviz render: %s\n", s.context->description().c_str());
    return -1;
}

// The renderer, the offscreen target, the panels and the frame sequence over them. Throws
// RenderError.
void openRenderer(const CLI::App& app, const RenderPlan& plan, const ModelLoad& model, Session& s) {
    const RenderOptions& o = plan.o;
    s.renderer = std::make_unique<Renderer>(RendererConfig{}, model.mesh);
    // 4 samples by default (they smooth the object's edges; lines, dots and text are smoothed
    // in their shaders either way). A sequence on a CPU rasteriser goes without: there they
    // cost 2.5-3x the frame, and a sequence is where the cost per frame counts.
    const int msaa = app.count("--msaa") ? o.msaa : o.frames > 0 && isSoftwareRasterizer() ? 0 : 4;
    s.target = std::make_unique<OffscreenTarget>(o.scene.width, o.scene.height, msaa);
    if (std::getenv("SLERPVIZ_VERBOSE"))
        std::fprintf(stderr, "slerpviz render: %dx%d, %d samples\n", o.scene.width, o.scene.height,
                     s.target->samples());
    if (plan.scene.showUi) s.ui = std::make_unique<HeadlessUi>(plan.scene, shaderDir());
    s.frames.emplace(*s.renderer, *s.target, s.ui.get());
    if (s.ui && o.scene.tab && !plan.deck) s.ui->showReadouts(int(*o.scene.tab), false);
}

// One image: drawn, encoded, written atomically. Returns the exit code.
int renderOneImage(RenderPlan& plan, Session& s, Timing& timing) {
    const std::string& out = plan.o.out;
    Image img;
    s.frames->renderInto(plan.scene, img);
    const double t0 = now();
    ImageEncoder encoder;
    const std::vector<std::uint8_t>& bytes = encoder.encode(img, imageFormat(plan.format));
    const double t1 = now();
    if (bytes.empty())
        return fail(kCmd, kExitCantCreate,
                    "cannot encode " + out + " as " + imageFormatName(imageFormat(plan.format)));
    if (std::string e = writeFileAtomic(out, bytes); !e.empty())
        return fail(kCmd, kExitCantCreate, e);
    timing.encode = t1 - t0;
    timing.write = now() - t1;
    return kExitOk;
}

// Numbered images: frame i is encoded and written on a worker while frame i + 1 is drawn. A
// failed write stops the drawing; the lowest-numbered failure is the one reported.
int renderImageSequence(const CLI::App& app, RenderPlan& plan, Session& s,
                        const std::function<double(int)>& hAt, Progress& progress, Timing& timing) {
    const RenderOptions& o = plan.o;
    FrameWriter writer(app.count("--encode-threads") ? o.encodeThreads : defaultEncodeThreads(),
                       imageFormat(plan.format));
    std::optional<DeckWalk> slides;
    if (plan.deck) slides.emplace(*plan.deck);
    std::string modelShown = modelFileOf(plan.scene); // the renderer's
    for (int i = 0; i < o.frames; ++i) {
        if (slides) {
            const DeckView* view = slides->next();
            if (!view) break; // (cursorCount said how many there are)
            plan.scene = slideScene(app, o, *view);
            if (const std::string file = modelFileOf(plan.scene); file != modelShown) {
                const ModelLoad m = loadObjModel(file); // checked before the first slide
                if (!m.ok) throw RenderError(m.error);
                s.renderer->setModel(m.mesh);
                s.frames->forgetDrawn();
                modelShown = file;
            }
            if (s.ui)
                s.ui->showReadouts(int(o.scene.tab ? *o.scene.tab : view->tab),
                                   view->homeworkAnswer);
        } else {
            plan.scene.h = hAt(i);
        }
        Image img = writer.takeImage();
        s.frames->renderInto(plan.scene, img);
        if (!writer.submit(i, plan.frameName(i), std::move(img))) break;
        progress.frameDone();
    }
    const std::string e = writer.finish();
    timing.encode = writer.encodeSeconds();
    timing.write = writer.writeSeconds();
    timing.wait = writer.waitSeconds();
    if (!e.empty()) return fail(kCmd, writer.outOfMemory() ? kExitSoftware : kExitCantCreate, e);
    return kExitOk;
}

// Every frame into its output: one image, a video, or numbered images (h over the whole range,
// or the deck's slides). Returns the exit code; throws RenderError.
int renderFrames(const CLI::App& app, RenderPlan& plan, Session& s) {
    Timing timing;
    const double wall0 = now();
    setActivity("drawing and encoding the frames");
    const int frames = plan.o.frames;
    int rc = kExitOk;
    if (frames == 0) {
        rc = renderOneImage(plan, s, timing);
    } else {
        Progress progress(kCmd, frames, progressShown(plan.o.showProgress));
        const SceneState& scene = plan.scene;
        double t0 = 0.0, t1 = 1.0; // the range playback runs over, extrapolation's too
        hRange(scene, t0, t1);
        const double hOne = scene.h;
        auto hAt = [&](int i) {
            return frames == 1 ? hOne : t0 + (t1 - t0) * double(i) / double(frames - 1);
        };
        rc = plan.video
                 ? renderVideo(s, plan.scene, plan.o.scene.width, plan.o.scene.height, frames, hAt,
                               plan.o.out, plan.format, plan.webm, progress, timing)
                 : renderImageSequence(app, plan, s, hAt, progress, timing);
        if (rc == kExitOk) progress.finish();
    }
    if (rc == kExitOk) printTiming(s, timing, now() - wall0);
    return rc;
}

} // namespace

int runRenderCommand(int argc, char** argv) {
    CLI::App app{
        "Render the visualizer's view with no display (EGL or OSMesa) into an image (" +
            outputFormatList(false) +
            "), a numbered image sequence, or a video (.gif, .mp4 or .webm; needs ffmpeg).\n" +
            kRotationFormsHelp,
        "slerpviz render"};
    RenderPlan plan;
    addRenderFlags(app, plan.o);
    if (int rc = parseCli(app, argc, argv); rc >= 0) return rc;
    if (int rc = checkRenderFlags(app, plan); rc >= 0) return rc;
    if (int rc = buildLesson(app, plan); rc >= 0) return rc;
    if (int rc = planOutputs(plan); rc >= 0) return rc;
    ModelLoad model;
    if (int rc = readModelAndMakeFolders(plan, model); rc >= 0) return rc;
    Session s;
    if (int rc = openContext(plan, s); rc >= 0) return rc;
    try {
        openRenderer(app, plan, model, s);
        return renderFrames(app, plan, s);
    } catch (const RenderError& e) {
        return fail(kCmd, kExitSoftware, e.what());
    }
}

} // namespace slerpviz
