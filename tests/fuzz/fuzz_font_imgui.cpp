// bakeWithImGuiStb: the baked code points packed at 16 px by imstb_truetype.h, as the program bakes
// them.
#define STB_TRUETYPE_IMPLEMENTATION
#define STBTT_STATIC
#include <imstb_truetype.h>

#define SLERPVIZ_FUZZ_BAKE bakeWithImGuiStb
#include "fuzz_font_bake.inc"
