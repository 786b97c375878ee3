# What leaves the program as files and streams: PNG (its own encoder and deflater) and JPEG image
# files written atomically, the frame writer's encoding threads for sequences, and the pipe into
# ffmpeg for videos. No GL: images come in as bytes (render/image.hpp).
# libdeflate: the PNG encoder's CRC-32 and Adler-32; stb: stb_image_write's JPEG encoder (both
# looked up in the top CMakeLists.txt).
find_package(Threads REQUIRED)
add_library(slerpviz_output STATIC
  png.cpp
  row_deflate.cpp
  image_file.cpp
  frame_writer.cpp
  program_pipe.cpp)
target_include_directories(slerpviz_output PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(slerpviz_output
  PUBLIC slerpviz_frame Threads::Threads
  PRIVATE slerpviz_io PkgConfig::DEFLATE PkgConfig::STB slerpviz_warnings)
