// A deliberate leak in our own code. Under LeakSanitizer, with the project's suppressions loaded,
// this program must still be reported (CTest expects it to fail): proof that the suppressions for
// the GL drivers' leaks do not hide leaks of ours.
#include <cstdio>

namespace slerpviz {

// noinline + volatile sink: the compiler cannot elide the allocation.
[[gnu::noinline]] int* leakOnPurpose() {
    int* p = new int[64];
    p[0] = 42;
    return p;
}

} // namespace slerpviz

int* volatile g_sink = nullptr;

int main() {
    g_sink = slerpviz::leakOnPurpose();
    g_sink = nullptr; // the only pointer is gone: a definite leak
    std::puts("leaked 256 bytes on purpose");
    return 0;
}
