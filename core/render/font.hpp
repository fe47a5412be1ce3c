// Text rasterisation into one glyph atlas (8-bit coverage). FreeType renders
// DejaVuSans when both are available; otherwise a built-in 5x7 bitmap font,
// scaled by whole pixels, keeps numbers on axes readable.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace motionlab {
namespace render {

class Font {
 public:
  // A glyph quad relative to the pen origin (on the baseline, y down), with
  // its atlas rectangle in atlas pixels.
  struct Quad {
    float x0, y0, x1, y1;
    float u0, v0, u1, v1;
  };

  // `spec` is a .ttf path, "builtin", or "" for DejaVuSans (falling back to
  // the built-in font when FreeType or the file is missing).
  explicit Font(const std::string& spec = "");
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  // The MOTIONLAB_FONT environment variable ("" when unset).
  static std::string env_spec();

  bool uses_freetype() const { return ft_ != nullptr; }
  // Unique per Font object in the process (never reused), so a GL atlas
  // texture can tell which font's pixels it holds.
  std::uint64_t id() const { return id_; }
  const std::string& source() const { return source_; }

  // Appends the quads of `utf8` at pixel size `px` (if out != nullptr) and
  // returns the advance width in pixels.
  double layout(const std::string& utf8, int px, std::vector<Quad>* out);
  // Height of capital letters above the baseline (for vertical centring).
  double cap_height(int px);

  int atlas_width() const { return atlas_w_; }
  int atlas_height() const { return atlas_h_; }
  const std::vector<std::uint8_t>& atlas() const { return atlas_; }
  // Increases whenever glyphs were added (the GL texture must be refreshed).
  std::uint64_t version() const { return version_; }

 private:
  struct Glyph {
    int x = 0, y = 0, w = 0, h = 0;  // atlas rectangle
    int left = 0, top = 0;           // bitmap offset from the pen (top = rows above baseline)
    double advance = 0.0;
  };
  const Glyph& glyph(std::uint32_t codepoint, int px);
  Glyph rasterise_builtin(std::uint32_t codepoint, int px);
  Glyph rasterise_freetype(std::uint32_t codepoint, int px);
  void place(Glyph& g, const std::vector<std::uint8_t>& bitmap);

  struct FT;
  std::unique_ptr<FT> ft_;
  std::string source_;
  std::map<std::pair<int, std::uint32_t>, Glyph> cache_;
  std::vector<std::uint8_t> atlas_;
  int atlas_w_ = 1024, atlas_h_ = 256;
  int shelf_x_ = 1, shelf_y_ = 1, shelf_h_ = 0;
  std::uint64_t version_ = 1;
  std::uint64_t id_;
};

// Decodes UTF-8 (invalid bytes become U+FFFD).
std::vector<std::uint32_t> decode_utf8(const std::string& s);

}  // namespace render
}  // namespace motionlab
