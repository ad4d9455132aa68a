#include "PngImage.hpp"

#include <cmath>

#include "GranOO/Util/AtomicFile.hpp"
#include "GranOO/Util/Error.hpp"

#include <png.h>

namespace App {
namespace {

void AppendBytes(png_structp png, png_bytep data, png_size_t size) {
  auto* out = static_cast<std::string*>(png_get_io_ptr(png));
  out->append(reinterpret_cast<const char*>(data), size);
}
void NoFlush(png_structp) {}

} // namespace

PngImage::PngImage(int width, int height, Rgb background)
    : width_(width), height_(height),
      pixels_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3) {
  for (std::size_t i = 0; i < pixels_.size(); i += 3)
    for (int c = 0; c < 3; ++c) pixels_[i + static_cast<std::size_t>(c)] = background[c];
}

void PngImage::Set(int x, int y, Rgb colour) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
  const std::size_t at = 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                              static_cast<std::size_t>(x));
  for (int c = 0; c < 3; ++c) pixels_[at + static_cast<std::size_t>(c)] = colour[c];
}

void PngImage::Blend(int x, int y, Rgb colour, double weight) {
  const Rgb under = Get(x, y);
  Rgb mixed;
  for (int c = 0; c < 3; ++c)
    mixed[c] = static_cast<std::uint8_t>(std::lround(weight * colour[c] + (1. - weight) * under[c]));
  Set(x, y, mixed);
}

PngImage::Rgb PngImage::Get(int x, int y) const {
  const std::size_t at = 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                              static_cast<std::size_t>(x));
  return {pixels_[at], pixels_[at + 1], pixels_[at + 2]};
}

void PngImage::Save(const std::string& path) const {
  std::string bytes;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    throw Util::Error("libpng: out of memory writing '" + path + "'");
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw Util::Error("libpng could not encode '" + path + "'");
  }
  png_set_write_fn(png, &bytes, AppendBytes, NoFlush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width_), static_cast<png_uint_32>(height_), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < height_; ++y)
    png_write_row(png, &pixels_[3 * static_cast<std::size_t>(y) * static_cast<std::size_t>(width_)]);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  Util::WriteFileAtomically(path, bytes);
}

} // namespace App
