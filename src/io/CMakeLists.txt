# Files and messages at the program's edge: reading bounded regular input files, writing output
# atomically (or straight into a device or FIFO), cleaning up temporaries on SIGINT/SIGTERM,
# quoting user-given values in messages, and finding the data folder (shaders, model, lessons).
# POSIX and the standard library only: no GL, no JSON.
add_library(slerpviz_io STATIC files.cpp output_file.cpp quote.cpp data_dir.cpp)
target_include_directories(slerpviz_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
# The installed data folder relative to the installed executable (../share/slerpviz), and the
# build tree's own folders, used only by executables inside the build folder (data_dir.hpp).
file(RELATIVE_PATH _data_from_exe "${CMAKE_INSTALL_FULL_BINDIR}" "${CMAKE_INSTALL_FULL_DATADIR}/slerpviz")
target_compile_definitions(slerpviz_io PRIVATE
  SLERPVIZ_DATA_FROM_EXE="${_data_from_exe}"
  SLERPVIZ_TREE_BINARY="${PROJECT_BINARY_DIR}"
  SLERPVIZ_TREE_SOURCE="${PROJECT_SOURCE_DIR}")
target_link_libraries(slerpviz_io PRIVATE slerpviz_warnings)
