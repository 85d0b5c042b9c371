// gen-bitmap-fonts X11_FONT_DIR OUT: writes OUT, GLUT's seven bitmap fonts
// as glBitmap cells, derived from the X11 fonts GLUT's were made from
// (Debian: xfonts-base for misc/, xfonts-75dpi for 75dpi/).
//
// The rule, measured against freeglut 3.4's glBitmap calls for every
// character of every font (1735 of the 1785 cells identical, byte for
// byte; README says which 50 differ and why):
//   - a font's cell height is the largest glyph ascent plus the largest
//     glyph descent plus one, and yorig is the largest descent plus one
//     (over the glyphs of the -ISO8859-1 file), xorig 0;
//   - character c's cell is its advance wide, rows bottom-up, ceil(w/8)
//     bytes a row, the leftmost pixel in the top bit; an ink pixel at
//     (x, y) from the glyph origin goes to column x, row y + yorig; ink
//     right of the advance stays in the padding bits when the glyph starts
//     at or right of its origin (glBitmap never draws them), else is cut;
//   - the characters a font lacks are its space: 127..159 in the fixed
//     fonts, 0..31 and 127..159 in Adobe's; and Adobe's ' ` - are the
//     glyphs of U+2019, U+2018 and U+2212 in its ISO10646-1 file (X11R6's
//     encoding, from which GLUT's data was made).
// The PCF format is X.Org's (libXfont's pcfread.c documents it); only the
// tables used here are read: metrics, bitmaps, encodings.
#include <zlib.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

[[noreturn]] void fail(const std::string &why) {
    std::fprintf(stderr, "gen-bitmap-fonts: %s\n", why.c_str());
    std::exit(1);
}

struct Glyph {
    int lsb = 0, rsb = 0, width = 0, ascent = 0, descent = 0;
    std::vector<std::vector<bool>> rows;  // ascent+descent rows, top first; rsb-lsb pixels each
};

class Pcf {
public:
    explicit Pcf(const std::string &path) : path_(path) {
        gzFile f = gzopen(path.c_str(), "rb");
        if (!f) fail(path + ": cannot read it (install the Debian packages xfonts-base and xfonts-75dpi)");
        char buf[65536];
        for (int n; (n = gzread(f, buf, sizeof buf)) > 0;) data_.insert(data_.end(), buf, buf + n);
        gzclose(f);
        if (data_.size() < 8 || std::string(data_.begin(), data_.begin() + 4) != std::string("\1fcp", 4))
            fail(path + ": not a PCF font");
        const uint32_t tables = u32(4, false);
        for (uint32_t i = 0; i < tables; i++) toc_[u32(8 + 16 * i, false)] = u32(8 + 16 * i + 12, false);
        read_metrics();
        read_bitmaps();
        read_encodings();
    }
    const Glyph *glyph(int code) const {
        const auto it = encoding_.find(code);
        return it == encoding_.end() ? nullptr : &glyphs_[it->second];
    }
    const std::vector<Glyph> &glyphs() const { return glyphs_; }

private:
    static constexpr uint32_t kMetrics = 1 << 2, kBitmaps = 1 << 3, kEncodings = 1 << 5;
    void need(size_t at, size_t n) const {
        if (at + n > data_.size()) fail(path_ + ": truncated PCF font");
    }
    uint32_t u32(size_t at, bool big) const {
        need(at, 4);
        uint32_t v = 0;
        for (int i = 0; i < 4; i++) v |= uint32_t(data_[at + i]) << (big ? 8 * (3 - i) : 8 * i);
        return v;
    }
    int s16(size_t at, bool big) const {
        need(at, 2);
        const uint16_t v = big ? uint16_t(data_[at] << 8 | data_[at + 1]) : uint16_t(data_[at + 1] << 8 | data_[at]);
        return static_cast<int16_t>(v);
    }
    // A table's offset past its format word; `big` from the format.
    size_t table(uint32_t type, uint32_t *format, bool *big) const {
        const auto it = toc_.find(type);
        if (it == toc_.end()) fail(path_ + ": a PCF font without the table " + std::to_string(type));
        *format = u32(it->second, false);
        *big = (*format & 4) != 0;
        return it->second + 4;
    }
    void read_metrics() {
        uint32_t format;
        bool big;
        size_t at = table(kMetrics, &format, &big);
        const bool compressed = (format & 0xffffff00) == 0x100;
        const uint32_t n = compressed ? uint32_t(s16(at, big)) : u32(at, big);
        at += compressed ? 2 : 4;
        for (uint32_t i = 0; i < n; i++) {
            Glyph g;
            if (compressed) {
                need(at, 5);
                g.lsb = data_[at] - 0x80, g.rsb = data_[at + 1] - 0x80, g.width = data_[at + 2] - 0x80;
                g.ascent = data_[at + 3] - 0x80, g.descent = data_[at + 4] - 0x80;
                at += 5;
            } else {
                g.lsb = s16(at, big), g.rsb = s16(at + 2, big), g.width = s16(at + 4, big);
                g.ascent = s16(at + 6, big), g.descent = s16(at + 8, big);
                at += 12;
            }
            glyphs_.push_back(g);
        }
    }
    void read_bitmaps() {
        uint32_t format;
        bool big;
        size_t at = table(kBitmaps, &format, &big);
        const uint32_t n = u32(at, big);
        if (n != glyphs_.size()) fail(path_ + ": bitmaps and metrics disagree");
        std::vector<uint32_t> offsets(n);
        for (uint32_t i = 0; i < n; i++) offsets[i] = u32(at + 4 + 4 * i, big);
        at += 4 + 4 * n + 16;  // the four padded sizes
        const size_t pad = size_t(1) << (format & 3), unit = size_t(1) << ((format >> 4) & 3);
        const bool msbyte = (format & 4) != 0, msbit = (format & 8) != 0;
        for (uint32_t i = 0; i < n; i++) {
            Glyph &g = glyphs_[i];
            const int w = g.rsb - g.lsb, h = g.ascent + g.descent;
            const size_t row_bytes = ((size_t(std::max(w, 0)) + 7) / 8 + pad - 1) / pad * pad;
            for (int y = 0; y < h; y++) {
                const size_t row = at + offsets[i] + size_t(y) * row_bytes;
                need(row, row_bytes);
                std::vector<bool> pixels(size_t(std::max(w, 0)));
                for (int x = 0; x < w; x++) {
                    size_t byte = size_t(x) / 8;
                    // Bytes within a scan unit are swapped when their order
                    // and the bit order differ (X's rule).
                    if (msbyte != msbit && unit > 1) byte = byte / unit * unit + (unit - 1 - byte % unit);
                    const int bit = msbit ? 7 - x % 8 : x % 8;
                    pixels[size_t(x)] = (data_[row + byte] >> bit) & 1;
                }
                g.rows.push_back(pixels);
            }
        }
    }
    void read_encodings() {
        uint32_t format;
        bool big;
        const size_t at = table(kEncodings, &format, &big);
        const int c2min = s16(at, big), c2max = s16(at + 2, big), c1min = s16(at + 4, big), c1max = s16(at + 6, big);
        const int per_row = c2max - c2min + 1;
        for (int b1 = c1min; b1 <= c1max; b1++)
            for (int b2 = c2min; b2 <= c2max; b2++) {
                const size_t k = size_t((b1 - c1min) * per_row + (b2 - c2min));
                const int index = s16(at + 10 + 2 * k, big) & 0xffff;
                if (index != 0xffff) encoding_[(b1 << 8) | b2] = index;
            }
    }
    std::string path_;
    std::vector<unsigned char> data_;
    std::map<uint32_t, uint32_t> toc_;  // table type -> offset
    std::vector<Glyph> glyphs_;
    std::map<int, int> encoding_;
};

struct FontFile {
    const char *id, *latin1, *unicode;  // GLUT's name, the -ISO8859-1 file, the ISO10646-1 file
    bool adobe;
};
const FontFile kFonts[] = {
    {"GLUT_BITMAP_9_BY_15", "misc/9x15-ISO8859-1.pcf.gz", "misc/9x15.pcf.gz", false},
    {"GLUT_BITMAP_8_BY_13", "misc/8x13-ISO8859-1.pcf.gz", "misc/8x13.pcf.gz", false},
    {"GLUT_BITMAP_TIMES_ROMAN_10", "75dpi/timR10-ISO8859-1.pcf.gz", "75dpi/timR10.pcf.gz", true},
    {"GLUT_BITMAP_TIMES_ROMAN_24", "75dpi/timR24-ISO8859-1.pcf.gz", "75dpi/timR24.pcf.gz", true},
    {"GLUT_BITMAP_HELVETICA_10", "75dpi/helvR10-ISO8859-1.pcf.gz", "75dpi/helvR10.pcf.gz", true},
    {"GLUT_BITMAP_HELVETICA_12", "75dpi/helvR12-ISO8859-1.pcf.gz", "75dpi/helvR12.pcf.gz", true},
    {"GLUT_BITMAP_HELVETICA_18", "75dpi/helvR18-ISO8859-1.pcf.gz", "75dpi/helvR18.pcf.gz", true},
};

// One glyph as its glBitmap cell: rows bottom-up, ceil(adv/8) bytes each.
std::vector<unsigned char> cell(const Glyph &g, int height, int yorig) {
    const int adv = g.width, row_bytes = (adv + 7) / 8;
    const int right = g.lsb >= 0 ? row_bytes * 8 : adv;
    std::vector<unsigned char> bits(size_t(row_bytes * height));
    for (size_t r = 0; r < g.rows.size(); r++) {
        const int row = g.ascent - 1 - int(r) + yorig;
        for (size_t i = 0; i < g.rows[r].size(); i++) {
            const int x = g.lsb + int(i);
            if (g.rows[r][i] && x >= 0 && x < right && row >= 0 && row < height)
                bits[size_t(row * row_bytes + x / 8)] |= uint8_t(0x80 >> (x % 8));
        }
    }
    return bits;
}

}  // namespace

int main(int argc, char **argv) {
    if (argc != 3) {
        std::fprintf(stderr, "usage: gen-bitmap-fonts X11_FONT_DIR OUT\n");
        return 2;
    }
    const std::string dir = std::string(argv[1]) + "/";
    std::ostringstream out;
    out << "/*\n * Generated by gen-bitmap-fonts from the X11 fonts in " << argv[1]
        << " (do not edit:\n * common/glut/gen_bitmap_fonts.cpp says how). LL_BITMAP_FONT(handle, height,\n"
        << " * yorig, advances[256], offsets[256], bits): cell c is advances[c] wide and\n"
        << " * height high, its rows bottom-up at bits + offsets[c]. No include guard.\n */\n";
    for (const FontFile &f : kFonts) {
        const Pcf latin1(dir + f.latin1), unicode(dir + f.unicode);
        int ascent = 0, descent = 0;
        for (const Glyph &g : latin1.glyphs()) ascent = std::max(ascent, g.ascent), descent = std::max(descent, g.descent);
        const int height = ascent + descent + 1, yorig = descent + 1;
        const Glyph *space = latin1.glyph(32);
        if (!space) fail(dir + f.latin1 + ": no space glyph");
        std::vector<int> advances(256), offsets(256);
        std::vector<unsigned char> bits;
        for (int c = 0; c < 256; c++) {
            const Glyph *g = latin1.glyph(c);
            if (f.adobe && (c == 0x27 || c == 0x60 || c == 0x2D))
                g = unicode.glyph(c == 0x27 ? 0x2019 : c == 0x60 ? 0x2018 : 0x2212);
            if (!g || (f.adobe && c < 32)) g = space;
            const std::vector<unsigned char> b = cell(*g, height, yorig);
            advances[size_t(c)] = g->width;
            offsets[size_t(c)] = int(bits.size());
            bits.insert(bits.end(), b.begin(), b.end());
        }
        out << "LL_BITMAP_FONT(" << f.id << ", " << height << ", " << yorig << ",\n  (";
        for (int c = 0; c < 256; c++) out << (c ? "," : "") << advances[size_t(c)];
        out << "),\n  (";
        for (int c = 0; c < 256; c++) out << (c ? "," : "") << offsets[size_t(c)];
        out << "),\n  (";
        for (size_t i = 0; i < bits.size(); i++) out << (i ? (i % 32 ? "," : ",\n   ") : "") << int(bits[i]);
        out << "))\n";
    }
    const std::string tmp = std::string(argv[2]) + ".tmp";
    {
        std::ofstream o(tmp);
        o << out.str();
        if (!o.flush()) fail(tmp + ": cannot write it");
    }
    if (std::rename(tmp.c_str(), argv[2]) != 0) fail(std::string(argv[2]) + ": cannot write it");
    return 0;
}
