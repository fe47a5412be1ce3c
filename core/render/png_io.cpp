// PNG encoding and decoding through libpng (RGB8 images, row 0 at the top).
#include <png.h>

#include <cstdint>
#include <cstdio>
#include <vector>
#include <memory>
#include <stdexcept>

#include "motionlab/render.hpp"

namespace motionlab {
namespace render {
namespace {

void check_image(const Image& im) {
  require(im.width > 0 && im.height > 0, "image", "must have a positive width and height");
  require(im.pixels.size() == static_cast<size_t>(im.width) * im.height * 3, "image",
          "pixel buffer size does not match width * height * 3");
}

void on_error(png_structp png, png_const_charp msg) {
  auto* what = static_cast<std::string*>(png_get_error_ptr(png));
  if (what) *what = msg;
  png_longjmp(png, 1);
}
void on_warning(png_structp, png_const_charp) {}

// libpng reports errors by longjmp, so no C++ object with a destructor may
// live in the frames it jumps over: everything is set up before setjmp.
void encode_pixels(int width, int height, const std::uint8_t* pixels, int channels, png_rw_ptr write_fn,
                   void* io) {
  std::string err;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &err, on_error, on_warning);
  if (!png) throw std::runtime_error("libpng: out of memory");
  png_infop info = png_create_info_struct(png);
  std::vector<png_bytep> rows(static_cast<size_t>(height));
  for (int r = 0; r < height; ++r)
    rows[static_cast<size_t>(r)] = const_cast<png_bytep>(pixels + static_cast<size_t>(r) * width * channels);
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("libpng: " + (err.empty() ? std::string("write failed") : err));
  }
  png_set_write_fn(png, io, write_fn, nullptr);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               channels == 4 ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 6);
  png_write_info(png, info);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
}

void encode(const Image& im, png_rw_ptr write_fn, void* io) {
  encode_pixels(im.width, im.height, im.pixels.data(), 3, write_fn, io);
}

}  // namespace

namespace detail {
std::vector<std::uint8_t> encode_png_rgba(int width, int height, const std::vector<std::uint8_t>& rgba) {
  require(width > 0 && height > 0 && rgba.size() == static_cast<size_t>(width) * height * 4, "image",
          "RGBA buffer size does not match width * height * 4");
  std::vector<std::uint8_t> out;
  encode_pixels(width, height, rgba.data(), 4,
                [](png_structp png, png_bytep data, png_size_t n) {
                  auto* v = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
                  v->insert(v->end(), data, data + n);
                },
                &out);
  return out;
}
}  // namespace detail

std::vector<std::uint8_t> encode_png(const Image& im) {
  check_image(im);
  std::vector<std::uint8_t> out;
  encode(im,
         [](png_structp png, png_bytep data, png_size_t n) {
           auto* v = static_cast<std::vector<std::uint8_t>*>(png_get_io_ptr(png));
           v->insert(v->end(), data, data + n);
         },
         &out);
  return out;
}

void write_png(const Image& im, const std::string& path) {
  check_image(im);
  const std::vector<std::uint8_t> bytes = encode_png(im);
  std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "wb"), &std::fclose);
  if (!f) invalid("path", "cannot open '" + path + "' for writing");
  if (std::fwrite(bytes.data(), 1, bytes.size(), f.get()) != bytes.size())
    throw std::runtime_error("write_png: short write to '" + path + "'");
}

Image read_png(const std::string& path) {
  std::unique_ptr<FILE, int (*)(FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) invalid("path", "cannot open '" + path + "' for reading");
  unsigned char sig[8] = {0};
  if (std::fread(sig, 1, 8, f.get()) != 8 || png_sig_cmp(sig, 0, 8) != 0)
    invalid("path", "'" + path + "' is not a PNG file");
  std::string err;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &err, on_error, on_warning);
  if (!png) throw std::runtime_error("libpng: out of memory");
  png_infop info = png_create_info_struct(png);
  Image im;
  std::vector<png_bytep> rows;
  FILE* fp = f.get();
  if (!info || setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw std::runtime_error("libpng: " + (err.empty() ? std::string("read failed") : err));
  }
  png_init_io(png, fp);
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  // Normalise every colour type and depth to 8-bit RGB.
  png_set_strip_16(png);
  png_set_packing(png);
  png_set_palette_to_rgb(png);
  png_set_expand_gray_1_2_4_to_8(png);
  png_set_gray_to_rgb(png);
  png_set_strip_alpha(png);
  png_read_update_info(png, info);
  im.width = static_cast<int>(png_get_image_width(png, info));
  im.height = static_cast<int>(png_get_image_height(png, info));
  if (png_get_rowbytes(png, info) != static_cast<size_t>(im.width) * 3) png_error(png, "unexpected row layout");
  im.pixels.resize(static_cast<size_t>(im.width) * im.height * 3);
  rows.resize(static_cast<size_t>(im.height));
  for (int r = 0; r < im.height; ++r)
    rows[static_cast<size_t>(r)] = im.pixels.data() + static_cast<size_t>(r) * im.width * 3;
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  return im;
}

}  // namespace render
}  // namespace motionlab
