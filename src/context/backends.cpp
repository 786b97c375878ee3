// EGL (through glad_egl, libEGL dlopened) and OSMesa (dlopened) headless contexts.
#include "backends.hpp"

#include <glad/egl.h>
#include <glad/gl.h>

#include <dlfcn.h>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace slerpviz::headless_detail {
namespace {

// A data pointer from dlsym as a function pointer (POSIX guarantees the round trip).
GLADapiproc asProc(void* p) {
    GLADapiproc f = nullptr;
    static_assert(sizeof f == sizeof p);
    std::memcpy(&f, &p, sizeof f);
    return f;
}

const char* libraryPath(const char* envName, const char* fallback) {
    const char* env = std::getenv(envName);
    return (env && *env) ? env : fallback;
}

std::string dlError() {
    const char* e = dlerror();
    return e ? e : "unknown dlopen error";
}

// Version string of the current GL context, for descriptions.
std::string glDescription() {
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
    return std::string(renderer ? renderer : "?") + ", GL " + (version ? version : "?");
}

// After glad has loaded GL: the context must be 3.3 or later.
bool checkGlVersion(int gladVersion, std::string& error) {
    if (gladVersion == 0) {
        error = "GL functions could not be loaded from the context";
        return false;
    }
    if (GLAD_VERSION_MAJOR(gladVersion) * 10 + GLAD_VERSION_MINOR(gladVersion) < 33) {
        error = "GL " + std::to_string(GLAD_VERSION_MAJOR(gladVersion)) + "." +
                std::to_string(GLAD_VERSION_MINOR(gladVersion)) + " context, 3.3 core is needed";
        return false;
    }
    return true;
}

// ---------------------------------------------------------------------------------------- EGL

struct EglLibrary {
    void* handle = nullptr;
    PFNEGLGETPROCADDRESSPROC getProcAddress = nullptr;
};

GLADapiproc eglLoad(void* userptr, const char* name) {
    const auto* lib = static_cast<const EglLibrary*>(userptr);
    if (void* p = dlsym(lib->handle, name)) return asProc(p);
    return lib->getProcAddress ? reinterpret_cast<GLADapiproc>(lib->getProcAddress(name)) : nullptr;
}

GLADapiproc glLoadThroughEgl(void* userptr, const char* name) {
    const auto* lib = static_cast<const EglLibrary*>(userptr);
    return reinterpret_cast<GLADapiproc>(lib->getProcAddress(name));
}

std::string eglErrorName(EGLint e) {
    switch (e) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    default: return "EGL error " + std::to_string(e);
    }
}

class EglContext final : public HeadlessContext {
public:
    EglLibrary lib;
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
    EGLSurface surface = EGL_NO_SURFACE; // a 16x16 pbuffer when surfaceless contexts are missing
    std::string platform;
    std::string gl;

    ~EglContext() override {
        if (display == EGL_NO_DISPLAY) return;
        eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (surface != EGL_NO_SURFACE) eglDestroySurface(display, surface);
        if (context != EGL_NO_CONTEXT) eglDestroyContext(display, context);
        eglTerminate(display);
        // libEGL stays loaded: unloading drivers at exit is a known source of crashes.
    }
    HeadlessBackend backend() const override { return HeadlessBackend::Egl; }
    std::string description() const override { return "EGL " + platform + ", " + gl; }
};

bool isSoftwareDevice(EGLDeviceEXT dev) {
    if (!eglQueryDeviceStringEXT) return false;
    const char* ext = eglQueryDeviceStringEXT(dev, EGL_EXTENSIONS);
    return ext && std::strstr(ext, "EGL_MESA_device_software");
}

// Candidate displays in order: hardware devices (NVIDIA: EGL_EXT_platform_device), then Mesa's
// surfaceless platform, then software devices.
// eglGetPlatformDisplay is EGL 1.5, which glad only loads once a display reports 1.5; before
// that the EXT_platform_base form (EGLint attributes) is what the client extensions offer.
EGLDisplay platformDisplay(EGLenum platform, void* native) {
    if (eglGetPlatformDisplayEXT) return eglGetPlatformDisplayEXT(platform, native, nullptr);
    if (eglGetPlatformDisplay) return eglGetPlatformDisplay(platform, native, nullptr);
    return EGL_NO_DISPLAY;
}

std::vector<std::pair<std::string, EGLDisplay>> candidateDisplays(std::string& notes) {
    std::vector<std::pair<std::string, EGLDisplay>> out, software;
    if (GLAD_EGL_EXT_platform_device && eglQueryDevicesEXT) {
        EGLDeviceEXT devs[8];
        EGLint n = 0;
        if (eglQueryDevicesEXT(8, devs, &n)) {
            for (EGLint i = 0; i < n; ++i) {
                EGLDisplay d = platformDisplay(EGL_PLATFORM_DEVICE_EXT, devs[i]);
                if (d == EGL_NO_DISPLAY) continue;
                (isSoftwareDevice(devs[i]) ? software : out).push_back({"device " + std::to_string(i), d});
            }
        }
    }
    if (GLAD_EGL_MESA_platform_surfaceless) {
        EGLDisplay d = platformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY);
        if (d != EGL_NO_DISPLAY) out.push_back({"surfaceless", d});
        else notes += "surfaceless platform: no display (" + eglErrorName(eglGetError()) + "); ";
    } else {
        notes += "no EGL_MESA_platform_surfaceless; ";
    }
    out.insert(out.end(), software.begin(), software.end());
    return out;
}

bool makeContext(EglContext& c, std::string& error) {
    if (!eglBindAPI(EGL_OPENGL_API)) {
        error = "eglBindAPI(EGL_OPENGL_API) failed: " + eglErrorName(eglGetError());
        return false;
    }
    EGLConfig config = nullptr;
    EGLint count = 0;
    for (EGLint surfaceType : {EGLint(EGL_PBUFFER_BIT), EGLint(0)}) {
        const EGLint attribs[] = {EGL_SURFACE_TYPE, surfaceType, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                  EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_NONE};
        if (eglChooseConfig(c.display, attribs, &config, 1, &count) && count > 0) break;
    }
    if (count <= 0) {
        error = "no EGL config with desktop OpenGL and 8-bit RGB";
        return false;
    }
    const EGLint ctxAttribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                 EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    c.context = eglCreateContext(c.display, config, EGL_NO_CONTEXT, ctxAttribs);
    if (c.context == EGL_NO_CONTEXT) {
        error = "eglCreateContext (GL 3.3 core) failed: " + eglErrorName(eglGetError());
        return false;
    }
    if (!eglMakeCurrent(c.display, EGL_NO_SURFACE, EGL_NO_SURFACE, c.context)) {
        const EGLint pb[] = {EGL_WIDTH, 16, EGL_HEIGHT, 16, EGL_NONE};
        c.surface = eglCreatePbufferSurface(c.display, config, pb);
        if (c.surface == EGL_NO_SURFACE || !eglMakeCurrent(c.display, c.surface, c.surface, c.context)) {
            error = "eglMakeCurrent failed: " + eglErrorName(eglGetError());
            return false;
        }
    }
    return checkGlVersion(gladLoadGLUserPtr(glLoadThroughEgl, &c.lib), error);
}

// ------------------------------------------------------------------------------------- OSMesa
#if SLERPVIZ_HAVE_OSMESA

// From <GL/osmesa.h> (Mesa 22): not included, so that no second GL header meets glad's.
constexpr int kOsMesaFormat = 0x22, kOsMesaRgba = 0x1908, kOsMesaDepthBits = 0x30,
              kOsMesaStencilBits = 0x31, kOsMesaProfile = 0x33, kOsMesaCoreProfile = 0x34,
              kOsMesaMajor = 0x36, kOsMesaMinor = 0x37;
using OsMesaContextHandle = void*;
using PfnCreateAttribs = OsMesaContextHandle (*)(const int*, OsMesaContextHandle);
using PfnMakeCurrent = unsigned char (*)(OsMesaContextHandle, void*, unsigned, int, int);
using PfnDestroy = void (*)(OsMesaContextHandle);
using PfnGetProc = void* (*)(const char*);

class OsMesaContext final : public HeadlessContext {
public:
    void* handle = nullptr;
    OsMesaContextHandle context = nullptr;
    PfnDestroy destroy = nullptr;
    PfnGetProc getProc = nullptr;
    std::vector<unsigned char> buffer; // the context's (unused) 16x16 colour buffer
    std::string gl;

    ~OsMesaContext() override {
        if (context && destroy) destroy(context);
    }
    HeadlessBackend backend() const override { return HeadlessBackend::OsMesa; }
    std::string description() const override { return "OSMesa, " + gl; }
};

GLADapiproc glLoadThroughOsMesa(void* userptr, const char* name) {
    return asProc(static_cast<const OsMesaContext*>(userptr)->getProc(name));
}

#endif // SLERPVIZ_HAVE_OSMESA

} // namespace

std::unique_ptr<HeadlessContext> createEglContext(std::string& error) {
    auto c = std::make_unique<EglContext>();
    const char* path = libraryPath("SLERPVIZ_EGL_LIBRARY", "libEGL.so.1");
    c->lib.handle = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!c->lib.handle) {
        error = std::string("cannot load ") + path + " (" + dlError() + ")";
        return nullptr;
    }
    c->lib.getProcAddress = reinterpret_cast<PFNEGLGETPROCADDRESSPROC>(asProc(dlsym(c->lib.handle, "eglGetProcAddress")));
    if (!c->lib.getProcAddress || !gladLoadEGLUserPtr(EGL_NO_DISPLAY, eglLoad, &c->lib)) {
        error = std::string(path) + " is not a usable EGL library";
        return nullptr;
    }
    std::string notes;
    for (const auto& [name, display] : candidateDisplays(notes)) {
        EGLint major = 0, minor = 0;
        if (!eglInitialize(display, &major, &minor)) {
            notes += name + ": eglInitialize failed (" + eglErrorName(eglGetError()) + "); ";
            continue;
        }
        c->display = display;
        gladLoadEGLUserPtr(display, eglLoad, &c->lib); // the display's extensions
        std::string err;
        if (makeContext(*c, err)) {
            c->platform = name;
            c->gl = glDescription();
            return c;
        }
        notes += name + ": " + err + "; ";
        if (c->context != EGL_NO_CONTEXT) eglDestroyContext(display, c->context);
        c->context = EGL_NO_CONTEXT;
        eglTerminate(display);
        c->display = EGL_NO_DISPLAY;
    }
    while (!notes.empty() && (notes.back() == ' ' || notes.back() == ';')) notes.pop_back();
    error = notes.empty() ? "no EGL display (no device, no surfaceless platform)" : notes;
    return nullptr;
}

#if SLERPVIZ_HAVE_OSMESA
namespace {

std::unique_ptr<OsMesaContext> makeOsMesaContext(std::string& error);

// Mesa's OSMesa crashes inside itself (SIGSEGV) when GALLIUM_DRIVER names a driver it lacks
// (zink, iris, a typo) or MESA_GLSL_VERSION_OVERRIDE is too low, where EGL fails cleanly. So the
// context is made first in a child process: if the child dies, this process reports why instead
// of dying too. It costs one more context creation (fork to exit 64 ms here, under strace),
// only when OSMesa is used.
bool osMesaSurvivesInAChild(std::string& error) {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) return true; // cannot probe: try it here
    std::fflush(nullptr);
    const pid_t pid = ::fork();
    if (pid < 0) {
        ::close(fds[0]);
        ::close(fds[1]);
        return true;
    }
    if (pid == 0) {
        ::close(fds[0]);
        // Quiet: the parent makes the context again and Mesa says its warnings there; a crash
        // report (a sanitizer's) from here would only garble the one-line message.
        if (const int null = ::open("/dev/null", O_WRONLY); null >= 0) ::dup2(null, STDERR_FILENO);
        std::signal(SIGSEGV, SIG_DFL);
        std::string why;
        const bool ok = makeOsMesaContext(why) != nullptr;
        if (!ok) (void)!::write(fds[1], why.data(), why.size());
        ::_exit(ok ? 0 : 1); // no destructors, no atexit handlers of the parent's
    }
    ::close(fds[1]);
    std::string why;
    char buf[512];
    for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) != 0;) {
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) break;
        why.append(buf, size_t(n));
    }
    ::close(fds[0]);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {}
    if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return true;
    if (WIFSIGNALED(status)) {
        std::string env;
        for (const char* v : {"GALLIUM_DRIVER", "MESA_LOADER_DRIVER_OVERRIDE", "MESA_GLSL_VERSION_OVERRIDE",
                              "MESA_GL_VERSION_OVERRIDE", "LIBGL_ALWAYS_SOFTWARE"})
            if (const char* val = std::getenv(v)) env += std::string(env.empty() ? "" : ", ") + v + "=" + val;
        error = "Mesa's OSMesa crashed while making a context (signal " + std::to_string(WTERMSIG(status)) + ")" +
                (env.empty() ? std::string() : "; check the environment: " + env);
    } else {
        error = why.empty() ? "OSMesa could not make a GL 3.3 core context" : why;
    }
    return false;
}

} // namespace

std::unique_ptr<HeadlessContext> createOsMesaContext(std::string& error) {
    if (!osMesaSurvivesInAChild(error)) return nullptr;
    return makeOsMesaContext(error);
}

namespace {

std::unique_ptr<OsMesaContext> makeOsMesaContext(std::string& error) {
    auto c = std::make_unique<OsMesaContext>();
    const char* path = libraryPath("SLERPVIZ_OSMESA_LIBRARY", "libOSMesa.so.8");
    c->handle = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!c->handle) {
        error = std::string("cannot load ") + path + " (" + dlError() + "; install libosmesa6)";
        return nullptr;
    }
    auto sym = [&](const char* name) { return dlsym(c->handle, name); };
    auto create = reinterpret_cast<PfnCreateAttribs>(asProc(sym("OSMesaCreateContextAttribs")));
    auto makeCurrent = reinterpret_cast<PfnMakeCurrent>(asProc(sym("OSMesaMakeCurrent")));
    c->destroy = reinterpret_cast<PfnDestroy>(asProc(sym("OSMesaDestroyContext")));
    c->getProc = reinterpret_cast<PfnGetProc>(asProc(sym("OSMesaGetProcAddress")));
    if (!create || !makeCurrent || !c->destroy || !c->getProc) {
        error = std::string(path) + " lacks OSMesaCreateContextAttribs (OSMesa 11.2 or later is needed)";
        return nullptr;
    }
    const int attribs[] = {kOsMesaFormat, kOsMesaRgba, kOsMesaDepthBits, 24, kOsMesaStencilBits, 8,
                           kOsMesaProfile, kOsMesaCoreProfile, kOsMesaMajor, 3, kOsMesaMinor, 3, 0};
    c->context = create(attribs, nullptr);
    if (!c->context) {
        error = "OSMesaCreateContextAttribs (GL 3.3 core) failed";
        return nullptr;
    }
    c->buffer.assign(16 * 16 * 4, 0);
    constexpr unsigned kGlUnsignedByte = 0x1401;
    if (!makeCurrent(c->context, c->buffer.data(), kGlUnsignedByte, 16, 16)) {
        error = "OSMesaMakeCurrent failed";
        return nullptr;
    }
    if (!checkGlVersion(gladLoadGLUserPtr(glLoadThroughOsMesa, c.get()), error)) return nullptr;
    c->gl = glDescription();
    return c;
}

} // namespace
#endif // SLERPVIZ_HAVE_OSMESA

} // namespace slerpviz::headless_detail
