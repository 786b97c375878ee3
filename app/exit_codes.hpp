// Exit codes a script can test (BSD sysexits.h values, so they mean the same as elsewhere).
#pragma once

namespace slerpviz {

inline constexpr int kExitOk = 0;
inline constexpr int kExitUsage = 64;      // bad flags
inline constexpr int kExitDataErr = 65;    // bad rotation, bad scene file content
inline constexpr int kExitNoInput = 66;    // input file missing or unreadable
inline constexpr int kExitUnavailable = 69; // no GL context / no display
inline constexpr int kExitSoftware = 70;   // internal error (shader failed to build, ...)
inline constexpr int kExitCantCreate = 73; // cannot write the output file

} // namespace slerpviz
