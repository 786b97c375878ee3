# Files and messages at the program's edge: reading bounded regular input files, writing output
# atomically (or straight into a device or FIFO), cleaning up temporaries on SIGINT/SIGTERM, and
# quoting user-given values in messages. POSIX and the standard library only: no GL, no JSON.
add_library(slerpviz_io STATIC files.cpp output_file.cpp quote.cpp)
target_include_directories(slerpviz_io PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(slerpviz_io PRIVATE slerpviz_warnings)
