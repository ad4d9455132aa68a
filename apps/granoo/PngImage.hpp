#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace App {

// An RGB picture (8 bits per channel, rows from the top) written as PNG with libpng.
class PngImage {
public:
  using Rgb = std::array<std::uint8_t, 3>;
  PngImage(int width, int height, Rgb background);

  int Width() const { return width_; }
  int Height() const { return height_; }
  void Set(int x, int y, Rgb colour); // outside the picture: ignored
  // weight x colour + (1 - weight) x the pixel's (inside the picture).
  void Blend(int x, int y, Rgb colour, double weight);
  Rgb Get(int x, int y) const;
  // Writes the picture to path atomically (temporary file + rename); Util::Error on failure.
  void Save(const std::string& path) const;

private:
  int width_, height_;
  std::vector<std::uint8_t> pixels_; // width * height * 3
};

} // namespace App
