# The font check: whether stb_truetype can be handed a font file (truetype_check.hpp). Plain C++,
# no stb, no GL: the renderer's font lookup uses it, and so does the fuzz tree (GL off).
add_library(slerpviz_font_check STATIC truetype_check.cpp)
target_include_directories(slerpviz_font_check PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(slerpviz_font_check PRIVATE slerpviz_warnings)
