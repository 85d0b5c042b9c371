// The quirk table (quirks.h). Each entry has a test that shows it on Mesa:
// tests/conformance/quirks.c, one panel a quirk, where --reference spec
// differs from Mesa and the default reference does not.
#include "quirks.h"

namespace ll::ref {

namespace {
bool g_follow_mesa = true;
}

const std::vector<Quirk> &quirk_table() {
    static const std::vector<Quirk> table = {
        {QuirkId::MaterialAtNextDraw, "material-at-next-draw", "2.14.3",
         "glMaterial changes the material at once; glEnable(GL_COLOR_MATERIAL) and glColorMaterial then make "
         "the tracked properties the current colour",
         "a glMaterial outside glBegin/glEnd is kept as a current attribute and applied again at the next "
         "draw, over a glEnable(GL_COLOR_MATERIAL) or glColorMaterial that came in between",
         "22.3 (Debian 12)"},
        {QuirkId::ScalarCallVectorPname, "scalar-call-vector-pname", "2.14.1, 2.14.2",
         "glLightf, glMaterialf and glLightModelf take only the scalar parameters (Table 2.10); a vector one, "
         "such as GL_POSITION, is GL_INVALID_ENUM and changes nothing",
         "takes the value v as the vector (v, 0, 0, 0): glLightf(GL_LIGHT0, GL_POSITION, 1) makes light 0 "
         "directional from +x",
         "22.3 (Debian 12)"},
    };
    return table;
}

bool quirk(QuirkId) { return g_follow_mesa; }
void set_follow_mesa(bool follow) { g_follow_mesa = follow; }

}  // namespace ll::ref
