#include "hvg/io/image.h"

#include <png.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <string_view>
#include <vector>

#include "hvg/util/error.h"
#include "read_file.h"

namespace hvg {

namespace {

constexpr long long kMaxSide = 1 << 20;      // Grid's limit
constexpr long long kMaxPixels = 1LL << 28;  // 16384^2: keeps the decode buffers sane

/// 8-bit grey of an 8-bit RGB pixel (Rec. 601 luma, rounded; integers only).
int luma(int r, int g, int b) { return (299 * r + 587 * g + 114 * b + 500) / 1000; }

using GreyImage = ImagePixels;

void checkSize(long long w, long long h, const std::string& name, int line, const char* format) {
  if (w <= 0 || h <= 0)
    throw ParseError(name, line,
                     std::string(format) + " image has zero size (" + std::to_string(w) + " x " +
                         std::to_string(h) + ")");
  if (w > kMaxSide || h > kMaxSide || w * h > kMaxPixels)
    throw ParseError(name, line,
                     std::string(format) + " image " + std::to_string(w) + " x " +
                         std::to_string(h) + " is larger than the supported " +
                         std::to_string(kMaxSide) + " per side / 2^28 pixels");
}

// ---- PNG (libpng; errors leave libpng by longjmp into the small functions below, which hold no
// C++ objects, and become exceptions in the caller).

struct PngSource {
  const unsigned char* data;
  size_t size;
  size_t pos;
};

struct PngState {
  png_structp png = nullptr;
  png_infop info = nullptr;
  PngSource source{nullptr, 0, 0};
  char message[256] = {0};
  char warning[256] = {0};  // the last warning: libpng explains some errors there
  ~PngState() {
    if (png) png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
  }
};

void pngError(png_structp png, png_const_charp message) {
  auto* state = static_cast<PngState*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof state->message, "%s", message);
  png_longjmp(png, 1);
}

void pngWarning(png_structp png, png_const_charp message) {
  auto* state = static_cast<PngState*>(png_get_error_ptr(png));
  std::snprintf(state->warning, sizeof state->warning, "%s", message);
}

std::string pngMessage(const PngState& state) {
  std::string m = state.message;
  if (state.warning[0]) m += std::string(" (") + state.warning + ")";
  return m;
}

void pngRead(png_structp png, png_bytep out, png_size_t length) {
  auto* state = static_cast<PngState*>(png_get_error_ptr(png));
  PngSource& s = state->source;
  if (length > s.size - s.pos) png_error(png, "truncated PNG data: the file ends early");
  std::memcpy(out, s.data + s.pos, length);
  s.pos += length;
}

struct PngHeader {
  png_uint_32 width;
  png_uint_32 height;
  int channels;  // after the transforms: 1 grey, 2 grey+alpha, 3 RGB, 4 RGBA; all 8-bit
  size_t rowBytes;
  int bitDepth;
  int colorType;
};

bool pngReadHeader(PngState* state, PngHeader* header) {
  if (setjmp(png_jmpbuf(state->png))) return false;
  png_set_read_fn(state->png, state, pngRead);
  png_set_user_limits(state->png, kMaxSide, kMaxSide);
  png_read_info(state->png, state->info);
  header->width = png_get_image_width(state->png, state->info);
  header->height = png_get_image_height(state->png, state->info);
  header->bitDepth = png_get_bit_depth(state->png, state->info);
  header->colorType = png_get_color_type(state->png, state->info);
  if (header->colorType == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(state->png);
  if (header->colorType == PNG_COLOR_TYPE_GRAY && header->bitDepth < 8)
    png_set_expand_gray_1_2_4_to_8(state->png);
  if (png_get_valid(state->png, state->info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(state->png);
  if (header->bitDepth == 16) png_set_scale_16(state->png);
  if (header->bitDepth < 8) png_set_packing(state->png);
  png_set_interlace_handling(state->png);
  png_read_update_info(state->png, state->info);
  header->channels = png_get_channels(state->png, state->info);
  header->rowBytes = png_get_rowbytes(state->png, state->info);
  return true;
}

bool pngReadRows(PngState* state, png_bytepp rows) {
  if (setjmp(png_jmpbuf(state->png))) return false;
  png_read_image(state->png, rows);
  return true;
}

/// A bogus IHDR must not make us allocate gigabytes: deflate compresses at most ~1032:1, so the
/// IDAT chunks must hold at least 1/1032 of the filtered rows.
void checkPngDataSize(const std::string& bytes, const PngHeader& header, const std::string& name) {
  size_t idat = 0;
  for (size_t pos = 8; pos + 12 <= bytes.size();) {
    const auto byte = [&](size_t i) {
      return static_cast<size_t>(static_cast<unsigned char>(bytes[i]));
    };
    const size_t length =
        byte(pos) << 24 | byte(pos + 1) << 16 | byte(pos + 2) << 8 | byte(pos + 3);
    if (bytes.compare(pos + 4, 4, "IDAT") == 0) idat += length;
    if (length > bytes.size() - pos - 12) break;
    pos += 12 + length;
  }
  int fileChannels = 1;
  if (header.colorType == PNG_COLOR_TYPE_GRAY_ALPHA) fileChannels = 2;
  if (header.colorType == PNG_COLOR_TYPE_RGB) fileChannels = 3;
  if (header.colorType == PNG_COLOR_TYPE_RGB_ALPHA) fileChannels = 4;
  const double rowBytes =
      1.0 + std::ceil(static_cast<double>(header.width) * fileChannels * header.bitDepth / 8.0);
  const double raw = rowBytes * static_cast<double>(header.height);
  if (static_cast<double>(idat) * 1032.0 + 64.0 < raw)
    throw ParseError(name, 0,
                     "truncated PNG data: " + std::to_string(idat) +
                         " bytes of image data cannot hold " + std::to_string(header.width) +
                         " x " + std::to_string(header.height) + " pixels");
}

GreyImage decodePng(const std::string& bytes, const std::string& name) {
  PngState state;
  state.source = {reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size(), 0};
  state.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &state, pngError, pngWarning);
  if (!state.png) throw ParseError(name, 0, "cannot initialise libpng");
  state.info = png_create_info_struct(state.png);
  if (!state.info) throw ParseError(name, 0, "cannot initialise libpng");
  PngHeader header{};
  if (!pngReadHeader(&state, &header))
    throw ParseError(name, 0, "bad PNG header: " + pngMessage(state));
  checkSize(header.width, header.height, name, 0, "PNG");
  checkPngDataSize(bytes, header, name);
  const int channels = header.channels;
  if (channels < 1 || channels > 4 ||
      header.rowBytes != static_cast<size_t>(header.width) * static_cast<size_t>(channels))
    throw ParseError(name, 0,
                     "unsupported PNG pixel layout (" + std::to_string(channels) +
                         " channels, bit depth " + std::to_string(header.bitDepth) +
                         ", colour type " + std::to_string(header.colorType) + ")");
  std::vector<uint8_t> pixels(header.rowBytes * header.height);
  std::vector<png_bytep> rows(header.height);
  for (size_t r = 0; r < header.height; ++r) rows[r] = pixels.data() + r * header.rowBytes;
  if (!pngReadRows(&state, rows.data()))
    throw ParseError(name, 0, "bad PNG pixel data: " + pngMessage(state));
  GreyImage image;
  image.width = static_cast<int>(header.width);
  image.height = static_cast<int>(header.height);
  const size_t n = static_cast<size_t>(header.width) * header.height;
  image.grey.resize(n);
  const bool hasAlpha = channels == 2 || channels == 4;
  if (hasAlpha) image.alpha.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const uint8_t* p = pixels.data() + i * static_cast<size_t>(channels);
    image.grey[i] = static_cast<uint8_t>(channels >= 3 ? luma(p[0], p[1], p[2]) : p[0]);
    if (hasAlpha) image.alpha[i] = p[channels - 1];
  }
  return image;
}

// ---- PGM / PPM / PBM (netpbm): P1..P6, '#' comments in the header, maxval up to 65535.

class PnmReader {
 public:
  PnmReader(const std::string& bytes, const std::string& name) : b_(bytes), name_(name) {}

  /// The next header or ASCII token (skipping blanks and comments); empty at the end.
  std::string_view token() {
    while (pos_ < b_.size()) {
      const char c = b_[pos_];
      if (c == '#') {
        while (pos_ < b_.size() && b_[pos_] != '\n') ++pos_;
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        if (c == '\n') ++line_;
        ++pos_;
      } else {
        break;
      }
    }
    const size_t start = pos_;
    while (pos_ < b_.size() && !std::isspace(static_cast<unsigned char>(b_[pos_])) &&
           b_[pos_] != '#')
      ++pos_;
    return std::string_view(b_).substr(start, pos_ - start);
  }

  long long number(const char* field, long long lo, long long hi) {
    const std::string_view t = token();
    if (t.empty())
      throw ParseError(name_, line_,
                       std::string("truncated header: expected field '") + field + "'");
    long long v = 0;
    bool ok = t.size() <= 12;
    for (const char c : t) ok = ok && c >= '0' && c <= '9';
    if (ok)
      for (const char c : t) v = v * 10 + (c - '0');
    if (!ok || v < lo || v > hi)
      throw ParseError(
          name_, line_,
          std::string("bad header field '") + field +
              "': " + (ok ? std::to_string(v) : "'" + std::string(t.substr(0, 20)) + "'") +
              " (expected an integer in " + std::to_string(lo) + ".." + std::to_string(hi) + ")");
    return v;
  }

  /// The next PBM digit: P1 allows the 0s and 1s without separators.
  std::string_view bitDigit() {
    const std::string_view t = token();
    if (t.size() > 1) pos_ -= t.size() - 1;
    return t.substr(0, 1);
  }

  /// Binary data starts after exactly one whitespace character following the last header field.
  void endHeader() {
    if (pos_ >= b_.size())
      throw ParseError(name_, line_, "truncated file: no pixel data after the header");
    if (b_[pos_] == '\n') ++line_;
    ++pos_;
  }

  size_t pos() const { return pos_; }
  int line() const { return line_; }
  const std::string& bytes() const { return b_; }

 private:
  const std::string& b_;
  const std::string& name_;
  size_t pos_ = 2;  // after the magic number
  int line_ = 1;
};

GreyImage decodePnm(const std::string& bytes, const std::string& name) {
  const char kind = bytes[1];
  const bool bitmap = kind == '1' || kind == '4';
  const bool colour = kind == '3' || kind == '6';
  const bool ascii = kind >= '1' && kind <= '3';
  const char* format = bitmap ? "PBM" : colour ? "PPM" : "PGM";
  PnmReader r(bytes, name);
  const long long w = r.number("width", 0, kMaxSide);
  const long long h = r.number("height", 0, kMaxSide);
  checkSize(w, h, name, r.line(), format);
  const long long maxval = bitmap ? 1 : r.number("maxval", 1, 65535);
  GreyImage image;
  image.width = static_cast<int>(w);
  image.height = static_cast<int>(h);
  const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
  const int channels = colour ? 3 : 1;
  // Sample value v in 0..maxval to 0..255, rounded to nearest.
  const auto scale = [maxval](long long v) {
    return static_cast<int>((v * 255 + maxval / 2) / maxval);
  };
  const auto store = [&](size_t i, const long long* s) {
    if (bitmap)
      image.grey[i] = s[0] ? 0 : 255;  // PBM: 1 is black
    else if (colour)
      image.grey[i] = static_cast<uint8_t>(luma(scale(s[0]), scale(s[1]), scale(s[2])));
    else
      image.grey[i] = static_cast<uint8_t>(scale(s[0]));
  };
  long long s[3] = {0, 0, 0};
  // Nothing of the header's size is allocated before the data is known to be long enough: an
  // ASCII sample takes at least one byte, a binary one exactly its size.
  if (ascii) {
    const size_t rest = bytes.size() - std::min(bytes.size(), r.pos());
    if (rest < n * static_cast<size_t>(channels))
      throw ParseError(name, r.line(),
                       "truncated pixel data: " + std::to_string(n) + " pixels cannot fit in the " +
                           std::to_string(rest) + " bytes left");
    image.grey.resize(n);
    for (size_t i = 0; i < n; ++i) {
      for (int c = 0; c < channels; ++c) {
        const std::string_view t = bitmap ? r.bitDigit() : r.token();
        const size_t x = i % static_cast<size_t>(w);
        const size_t y = i / static_cast<size_t>(w);
        const std::string where = "pixel (" + std::to_string(x) + ", " + std::to_string(y) + ")";
        if (t.empty())
          throw ParseError(name, r.line(),
                           "truncated pixel data: expected " + std::to_string(n) +
                               " pixels, the file ends at " + where);
        long long v = 0;
        bool ok = t.size() <= 6;
        for (const char ch : t) ok = ok && ch >= '0' && ch <= '9';
        if (ok)
          for (const char ch : t) v = v * 10 + (ch - '0');
        if (!ok || v > maxval)
          throw ParseError(name, r.line(),
                           "bad sample '" + std::string(t.substr(0, 20)) + "' at " + where +
                               " (expected an integer in 0.." + std::to_string(maxval) + ")");
        s[c] = v;
      }
      store(i, s);
    }
    return image;
  }
  r.endHeader();
  const unsigned char* data = reinterpret_cast<const unsigned char*>(bytes.data()) + r.pos();
  const size_t available = bytes.size() - r.pos();
  if (bitmap) {
    const size_t rowBytes = (static_cast<size_t>(w) + 7) / 8;
    if (available < rowBytes * static_cast<size_t>(h))
      throw ParseError(name, 0,
                       "truncated pixel data: expected " + std::to_string(rowBytes * h) +
                           " bytes, found " + std::to_string(available));
    image.grey.resize(n);
    for (size_t y = 0; y < static_cast<size_t>(h); ++y)
      for (size_t x = 0; x < static_cast<size_t>(w); ++x) {
        s[0] = (data[y * rowBytes + x / 8] >> (7 - x % 8)) & 1;
        store(y * static_cast<size_t>(w) + x, s);
      }
    return image;
  }
  const size_t sampleBytes = maxval > 255 ? 2 : 1;
  const size_t need = n * static_cast<size_t>(channels) * sampleBytes;
  if (available < need)
    throw ParseError(name, 0,
                     "truncated pixel data: expected " + std::to_string(need) + " bytes, found " +
                         std::to_string(available));
  image.grey.resize(n);
  for (size_t i = 0; i < n; ++i) {
    for (int c = 0; c < channels; ++c) {
      const size_t k = (i * static_cast<size_t>(channels) + static_cast<size_t>(c)) * sampleBytes;
      const long long v = sampleBytes == 2 ? (data[k] << 8 | data[k + 1]) : data[k];
      if (v > maxval)
        throw ParseError(name, 0,
                         "sample " + std::to_string(v) + " at pixel (" +
                             std::to_string(i % static_cast<size_t>(w)) + ", " +
                             std::to_string(i / static_cast<size_t>(w)) +
                             ") is larger than maxval " + std::to_string(maxval));
      s[c] = v;
    }
    store(i, s);
  }
  return image;
}

bool isPng(std::string_view b) {
  static const unsigned char kSig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  return b.size() >= 8 && std::memcmp(b.data(), kSig, 8) == 0;
}

bool isPnm(std::string_view b) {
  return b.size() >= 3 && b[0] == 'P' && b[1] >= '1' && b[1] <= '6' &&
         (std::isspace(static_cast<unsigned char>(b[2])) || b[2] == '#');
}

bool refusesAsImage(std::string_view start) { return !io_detail::looksLikeImage(start); }

}  // namespace

bool io_detail::looksLikeImage(std::string_view start) { return isPng(start) || isPnm(start); }

void io_detail::checkImageOptions(const ImageOptions& options) {
  if (options.threshold < 0 || options.threshold > 256)
    throw Error("ImageOptions::threshold " + std::to_string(options.threshold) +
                " must be in 0..256");
  if (options.rowOrder != ImageRowOrder::kTopRowIsY0 &&
      options.rowOrder != ImageRowOrder::kBottomRowIsY0)
    throw Error("ImageOptions::rowOrder " + std::to_string(static_cast<int>(options.rowOrder)) +
                " is not an ImageRowOrder value");
}

Grid readImageMap(const std::string& path, const ImageOptions& options) {
  io_detail::checkImageOptions(options);
  return decodeImageMap(io_detail::readWholeFile(path, io_detail::kMaxMapFileBytes, refusesAsImage),
                        path, options);
}

ImagePixels decodeImagePixels(const std::string& bytes, const std::string& path) {
  if (isPng(bytes)) return decodePng(bytes, path);
  if (isPnm(bytes)) return decodePnm(bytes, path);
  // What the file is not, never its bytes (it may be any file a map.yaml names).
  throw ParseError(path, 0,
                   bytes.empty() ? "not an image: the file is empty (expected a PNG, PGM or PPM)"
                                 : "not an image: expected a PNG, PGM or PPM, but the file starts "
                                   "with neither a PNG signature nor a netpbm magic number "
                                   "(P1 to P6)");
}

ImagePixels readImagePixels(const std::string& path) {
  return decodeImagePixels(
      io_detail::readWholeFile(path, io_detail::kMaxMapFileBytes, refusesAsImage), path);
}

Grid decodeImageMap(const std::string& bytes, const std::string& path,
                    const ImageOptions& options) {
  io_detail::checkImageOptions(options);
  const GreyImage image = decodeImagePixels(bytes, path);
  const bool flip = options.rowOrder == ImageRowOrder::kBottomRowIsY0;
  Grid grid(image.width, image.height);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const size_t i =
          static_cast<size_t>(y) * static_cast<size_t>(image.width) + static_cast<size_t>(x);
      if (options.transparentIsFree && !image.alpha.empty() && image.alpha[i] < 128) continue;
      const bool dark = image.grey[i] < options.threshold;
      if (dark == options.darkIsBlocked) grid.setBlocked(x, flip ? image.height - 1 - y : y, true);
    }
  return grid;
}

}  // namespace hvg
