// The web page's program: the window command (window_command.cpp), its flags from the page's
// address (page.js turns ?scene=...&h=0.5 into --scene ... --h 0.5). Its frames then run in the
// browser's animation frames (window_platform_web.cpp) after main has returned.
#include "commands.hpp"
#include "web_page.hpp"

#include <emscripten.h>

#include <cstdio>
#include <string_view>
#include <unistd.h>

int main(int argc, char** argv) {
    // A scratch folder for what is written (saved scenes, screenshots) before it is downloaded.
    ::chdir("/tmp");
    for (int i = 1; i < argc; ++i)
        if (std::string_view(argv[i]).starts_with("--size")) slerpviz::fixedCanvasSize = true;
    const int rc = slerpviz::runWindowCommand(argc, argv);
    if (rc != 0)
        EM_ASM({ Module.onFailure("slerpviz did not start (exit code " + $0 + "): " + Module.lastMessage()); },
               rc);
    return rc;
}
