// Glyph atlas with shelf packing; see font.hpp.
#include "font.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <fstream>

#if defined(MOTIONLAB_HAVE_FREETYPE)
#include <ft2build.h>
#include FT_FREETYPE_H
#endif

namespace motionlab {
namespace render {

// Built-in 5x7 font, ASCII 32..126: five column bytes per glyph, bit 0 = top row.
extern const std::uint8_t kBuiltinFont5x7[95][5];

struct Font::FT {
#if defined(MOTIONLAB_HAVE_FREETYPE)
  FT_Library lib = nullptr;
  FT_Face face = nullptr;
  int size = -1;
  ~FT() {
    if (face) FT_Done_Face(face);
    if (lib) FT_Done_FreeType(lib);
  }
#endif
};

std::vector<std::uint32_t> decode_utf8(const std::string& s) {
  std::vector<std::uint32_t> out;
  out.reserve(s.size());
  for (size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    const int n = c < 0x80 ? 0 : (c >> 5) == 0x6 ? 1 : (c >> 4) == 0xE ? 2 : (c >> 3) == 0x1E ? 3 : -1;
    if (n < 0) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    std::uint32_t cp = n == 0 ? c : (c & (0x3F >> n));
    bool ok = true;
    for (int k = 1; k <= n; ++k) {
      if (i + k >= s.size()) { ok = false; break; }
      const unsigned char d = static_cast<unsigned char>(s[i + k]);
      if ((d & 0xC0) != 0x80) { ok = false; break; }
      cp = (cp << 6) | (d & 0x3F);
    }
    if (!ok) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    out.push_back(cp);
    i += n + 1;
  }
  return out;
}

std::string Font::env_spec() {
  const char* env = std::getenv("MOTIONLAB_FONT");
  return env ? env : "";
}

Font::Font(const std::string& spec) {
  static std::atomic<std::uint64_t> next_id{1};
  id_ = next_id.fetch_add(1);
  atlas_.assign(static_cast<size_t>(atlas_w_) * atlas_h_, 0);
  const std::string& path = spec;
  if (path == "builtin") {
    source_ = "builtin";
    return;
  }
  std::vector<std::string> candidates;
  if (!path.empty()) candidates.push_back(path);
  candidates.push_back("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf");
  candidates.push_back("/usr/share/fonts/TTF/DejaVuSans.ttf");
  candidates.push_back("/usr/share/fonts/dejavu/DejaVuSans.ttf");
  candidates.push_back("/usr/local/share/fonts/DejaVuSans.ttf");
#if defined(MOTIONLAB_HAVE_FREETYPE)
  auto ft = std::make_unique<FT>();
  if (FT_Init_FreeType(&ft->lib) == 0) {
    for (const auto& c : candidates) {
      if (FT_New_Face(ft->lib, c.c_str(), 0, &ft->face) == 0) {
        source_ = c;
        ft_ = std::move(ft);
        return;
      }
      ft->face = nullptr;
    }
  }
#endif
  source_ = "builtin";
}

Font::~Font() = default;

void Font::place(Glyph& g, const std::vector<std::uint8_t>& bitmap) {
  if (g.w <= 0 || g.h <= 0) return;
  if (shelf_x_ + g.w + 1 > atlas_w_) {  // next shelf
    shelf_y_ += shelf_h_ + 1;
    shelf_x_ = 1;
    shelf_h_ = 0;
  }
  while (shelf_y_ + g.h + 1 > atlas_h_) {  // grow downwards; existing rectangles stay valid
    atlas_h_ *= 2;
    atlas_.resize(static_cast<size_t>(atlas_w_) * atlas_h_, 0);
  }
  g.x = shelf_x_;
  g.y = shelf_y_;
  for (int r = 0; r < g.h; ++r)
    std::copy(bitmap.begin() + static_cast<long>(r) * g.w, bitmap.begin() + static_cast<long>(r + 1) * g.w,
              atlas_.begin() + static_cast<long>(g.y + r) * atlas_w_ + g.x);
  shelf_x_ += g.w + 1;
  shelf_h_ = std::max(shelf_h_, g.h);
  ++version_;
}

Font::Glyph Font::rasterise_builtin(std::uint32_t cp, int px) {
  if (cp == 0x2212) cp = '-';  // minus sign
  if (cp < 32 || cp > 126) cp = '?';
  const int s = std::max(1, static_cast<int>(std::lround(px / 8.0)));
  Glyph g;
  g.w = 5 * s;
  g.h = 7 * s;
  g.left = 0;
  g.top = 7 * s;
  g.advance = 6 * s;
  std::vector<std::uint8_t> bmp(static_cast<size_t>(g.w) * g.h, 0);
  const std::uint8_t* cols = kBuiltinFont5x7[cp - 32];
  for (int c = 0; c < 5; ++c)
    for (int r = 0; r < 7; ++r)
      if (cols[c] & (1u << r))
        for (int dy = 0; dy < s; ++dy)
          for (int dx = 0; dx < s; ++dx) bmp[static_cast<size_t>(r * s + dy) * g.w + c * s + dx] = 255;
  if (cp == ' ') g.w = g.h = 0;
  place(g, bmp);
  return g;
}

Font::Glyph Font::rasterise_freetype(std::uint32_t cp, int px) {
  Glyph g;
#if defined(MOTIONLAB_HAVE_FREETYPE)
  FT_Face face = ft_->face;
  if (ft_->size != px) {
    FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(px));
    ft_->size = px;
  }
  FT_UInt index = FT_Get_Char_Index(face, cp);
  if (index == 0) index = FT_Get_Char_Index(face, '?');
  // Light hinting snaps heights to the pixel grid without distorting widths.
  if (FT_Load_Glyph(face, index, FT_LOAD_RENDER | FT_LOAD_TARGET_LIGHT) != 0) return g;
  const FT_GlyphSlot slot = face->glyph;
  const FT_Bitmap& b = slot->bitmap;
  g.w = static_cast<int>(b.width);
  g.h = static_cast<int>(b.rows);
  g.left = slot->bitmap_left;
  g.top = slot->bitmap_top;
  g.advance = slot->advance.x / 64.0;
  std::vector<std::uint8_t> bmp(static_cast<size_t>(g.w) * g.h);
  for (int r = 0; r < g.h; ++r)
    for (int c = 0; c < g.w; ++c) bmp[static_cast<size_t>(r) * g.w + c] = b.buffer[r * b.pitch + c];
  place(g, bmp);
#else
  (void)cp;
  (void)px;
#endif
  return g;
}

const Font::Glyph& Font::glyph(std::uint32_t cp, int px) {
  const auto key = std::make_pair(px, cp);
  auto it = cache_.find(key);
  if (it != cache_.end()) return it->second;
  Glyph g = ft_ ? rasterise_freetype(cp, px) : rasterise_builtin(cp, px);
  return cache_.emplace(key, g).first->second;
}

double Font::layout(const std::string& utf8, int px, std::vector<Quad>* out) {
  px = std::max(4, std::min(px, 256));
  double pen = 0.0;
  for (std::uint32_t cp : decode_utf8(utf8)) {
    const Glyph& g = glyph(cp, px);
    if (out && g.w > 0 && g.h > 0) {
      // Whole-pixel glyph origins keep stems crisp.
      const float x0 = static_cast<float>(std::round(pen) + g.left);
      const float y0 = static_cast<float>(-g.top);
      out->push_back({x0, y0, x0 + g.w, y0 + g.h, static_cast<float>(g.x),
                      static_cast<float>(g.y), static_cast<float>(g.x + g.w),
                      static_cast<float>(g.y + g.h)});
    }
    pen += g.advance;
  }
  return pen;
}

double Font::cap_height(int px) {
  px = std::max(4, std::min(px, 256));
  return glyph('H', px).top;
}

}  // namespace render
}  // namespace motionlab
