// bakeWithStb: the baked code points packed at 16 px by stb_truetype.h, as the program bakes them.
#define STB_TRUETYPE_IMPLEMENTATION
#define STBTT_STATIC
#include <stb_truetype.h>

#define SLERPVIZ_FUZZ_BAKE bakeWithStb
#include "fuzz_font_bake.inc"
