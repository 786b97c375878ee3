# Files and messages at the program's edge: reading bounded regular input files, writing output
# atomically (or straight into a device or FIFO), cleaning up temporaries on SIGINT/SIGTERM,
# quoting user-given values in messages, and finding the data folder (shaders, model, lessons).
# POSIX and the standard library only: no GL, no JSON.
add_library(slerpviz_io STATIC files.cpp output_file.cpp quote.cpp data_dir.cpp)
target_include_directories(slerpviz_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
# The installed data folder relative to the installed executable (../share/slerpviz); the build
# folder's marker holds the source tree's path for executables that were never installed
# (data_dir.hpp: buildTreeOf), so that no build path is compiled in.
file(RELATIVE_PATH _data_from_exe "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_DATADIR}/slerpviz")
target_compile_definitions(slerpviz_io PRIVATE SLERPVIZ_DATA_FROM_EXE="${_data_from_exe}")
file(WRITE ${PROJECT_BINARY_DIR}/slerpviz-source-tree "${PROJECT_SOURCE_DIR}\n")
target_link_libraries(slerpviz_io PRIVATE slerpviz_warnings)
