#include "svg_inspect.h"

#include <unistd.h>
#include <zlib.h>

#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

namespace yieldtrack::report::testing {
namespace fs = std::filesystem;

std::string read_text_file(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

namespace {

std::string decode_entities(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '&' && s.compare(i, 3, "&#x") == 0) {
      const std::size_t end = s.find(';', i);
      const unsigned long code = std::stoul(s.substr(i + 3, end - i - 3), nullptr, 16);
      if (code < 0x80)
        out += static_cast<char>(code);
      else
        out += '?';
      i = end;
    } else if (s.compare(i, 5, "&amp;") == 0) {
      out += '&';
      i += 4;
    } else if (s.compare(i, 4, "&lt;") == 0) {
      out += '<';
      i += 3;
    } else if (s.compare(i, 4, "&gt;") == 0) {
      out += '>';
      i += 3;
    } else {
      out += s[i];
    }
  }
  return out;
}

std::string strip_tags(const std::string& s) {
  std::string out;
  bool in_tag = false;
  for (char c : s) {
    if (c == '<')
      in_tag = true;
    else if (c == '>')
      in_tag = false;
    else if (!in_tag)
      out += c;
  }
  return out;
}

long count(const std::string& s, const std::string& what) {
  long n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

std::uint32_t be32(const unsigned char* p) {
  return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) |
         std::uint32_t(p[3]);
}

int paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  if (pa <= pb && pa <= pc) return a;
  return pb <= pc ? b : c;
}

}  // namespace

std::vector<std::string> svg_texts(const std::string& svg) {
  std::vector<std::string> texts;
  for (std::size_t p = svg.find("<text"); p != std::string::npos; p = svg.find("<text", p + 1)) {
    const std::size_t open_end = svg.find('>', p);
    const std::size_t close = svg.find("</text>", open_end);
    if (open_end == std::string::npos || close == std::string::npos) break;
    texts.push_back(decode_entities(strip_tags(svg.substr(open_end + 1, close - open_end - 1))));
  }
  return texts;
}

bool svg_well_formed(const std::string& svg) {
  if (svg.rfind("<?xml", 0) != 0) return false;
  if (count(svg, "<svg") != 1) return false;
  const std::size_t end = svg.rfind("</svg>");
  if (end == std::string::npos) return false;
  if (svg.find_first_not_of(" \n\r\t", end + 6) != std::string::npos) return false;
  return count(svg, "<text") == count(svg, "</text>") &&
         count(svg, "<g\n") + count(svg, "<g ") + count(svg, "<g>") == count(svg, "</g>");
}

Image decode_png(const fs::path& png_file) {
  const std::string data = read_text_file(png_file);
  const auto* bytes = reinterpret_cast<const unsigned char*>(data.data());
  if (data.size() < 8 || data.compare(1, 3, "PNG") != 0) throw std::runtime_error("not a PNG");
  Image image;
  int bit_depth = 0, color_type = 0, interlace = 0;
  std::string idat;
  for (std::size_t p = 8; p + 8 <= data.size();) {
    const std::uint32_t length = be32(bytes + p);
    const std::string type = data.substr(p + 4, 4);
    const unsigned char* body = bytes + p + 8;
    if (type == "IHDR") {
      image.width = static_cast<int>(be32(body));
      image.height = static_cast<int>(be32(body + 4));
      bit_depth = body[8];
      color_type = body[9];
      interlace = body[12];
    } else if (type == "IDAT") {
      idat.append(data, p + 8, length);
    }
    p += 12 + length;
  }
  if (bit_depth != 8 || (color_type != 6 && color_type != 2) || interlace != 0) {
    throw std::runtime_error("unsupported PNG layout");
  }
  const int channels = color_type == 6 ? 4 : 3;
  const std::size_t stride = static_cast<std::size_t>(image.width) * channels;
  std::vector<unsigned char> raw((stride + 1) * image.height);
  uLongf raw_size = raw.size();
  if (uncompress(raw.data(), &raw_size, reinterpret_cast<const Bytef*>(idat.data()), idat.size()) !=
          Z_OK ||
      raw_size != raw.size()) {
    throw std::runtime_error("PNG data does not inflate");
  }
  std::vector<unsigned char> previous(stride, 0), row(stride);
  image.pixels.resize(static_cast<std::size_t>(image.width) * image.height);
  for (int y = 0; y < image.height; ++y) {
    const unsigned char* line = raw.data() + y * (stride + 1);
    const int filter = line[0];
    for (std::size_t x = 0; x < stride; ++x) {
      const int a = x >= std::size_t(channels) ? row[x - channels] : 0;
      const int b = previous[x];
      const int c = x >= std::size_t(channels) ? previous[x - channels] : 0;
      int predictor = 0;
      if (filter == 1) predictor = a;
      if (filter == 2) predictor = b;
      if (filter == 3) predictor = (a + b) / 2;
      if (filter == 4) predictor = paeth(a, b, c);
      row[x] = static_cast<unsigned char>(line[1 + x] + predictor);
    }
    for (int x = 0; x < image.width; ++x) {
      auto& px = image.pixels[static_cast<std::size_t>(y) * image.width + x];
      for (int k = 0; k < 3; ++k) px[k] = row[x * channels + k];
      px[3] = channels == 4 ? row[x * channels + 3] : 255;
    }
    previous = row;
  }
  return image;
}

Image render_png(const fs::path& svg_file, const fs::path& png_file) {
  const std::string command =
      "rsvg-convert -f png -o '" + png_file.string() + "' '" + svg_file.string() + "' 2>/dev/null";
  if (std::system(command.c_str()) != 0) throw std::runtime_error("rsvg-convert failed");
  return decode_png(png_file);
}

long count_non_white(const Image& image) {
  long n = 0;
  for (const auto& px : image.pixels) {
    if (px[3] > 0 && (px[0] < 245 || px[1] < 245 || px[2] < 245)) ++n;
  }
  return n;
}

long count_near(const Image& image, int r, int g, int b, int tolerance) {
  long n = 0;
  for (const auto& px : image.pixels) {
    if (std::abs(px[0] - r) <= tolerance && std::abs(px[1] - g) <= tolerance &&
        std::abs(px[2] - b) <= tolerance)
      ++n;
  }
  return n;
}

TempDir::TempDir() {
  std::random_device device;
  path = fs::temp_directory_path() /
         ("yieldtrack-report-" + std::to_string(::getpid()) + "-" + std::to_string(device()));
  fs::create_directories(path);
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path, ec);
}

}  // namespace yieldtrack::report::testing
