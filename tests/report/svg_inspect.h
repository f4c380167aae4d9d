// Test helpers: the text PLplot's SVG driver writes (each label is a <text>
// element whose characters are &#x..; entities inside <tspan>), a parse-level
// well-formedness check, and rendering with rsvg-convert to a PNG decoded
// here (zlib) to count non-white pixels.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace yieldtrack::report::testing {

std::string read_text_file(const std::filesystem::path& file);
// All <text> contents of the SVG, decoded, one entry per <text> element.
std::vector<std::string> svg_texts(const std::string& svg);
// Starts with <?xml, has one <svg ...> root that is closed, and balanced
// <text>/<g> elements.
bool svg_well_formed(const std::string& svg);

struct Image {
  int width = 0, height = 0;
  std::vector<std::array<unsigned char, 4>> pixels;  // RGBA, row-major
};
// Renders `svg_file` with rsvg-convert into `png_file` and decodes it.
Image render_png(const std::filesystem::path& svg_file, const std::filesystem::path& png_file);
Image decode_png(const std::filesystem::path& png_file);
long count_non_white(const Image& image);
long count_near(const Image& image, int r, int g, int b, int tolerance);

// A fresh temporary folder removed at destruction.
struct TempDir {
  TempDir();
  ~TempDir();
  std::filesystem::path path;
};

}  // namespace yieldtrack::report::testing
