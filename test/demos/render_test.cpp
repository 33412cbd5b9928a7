// The picture library: map orientation (y down, or y up as RViz shows a map.yaml), inflated
// cells apart, axes in cells or metres, colours where things are drawn, scaling, errors.
#include <cairo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>

#include "hvg/domain/grid.h"
#include "hvg/util/error.h"
#include "render/render.h"

namespace hvg {
namespace {

struct Pixel {
  int r = 0;
  int g = 0;
  int b = 0;
};

class PngImage {
 public:
  explicit PngImage(const std::string& file)
      : surface_(cairo_image_surface_create_from_png(file.c_str()), cairo_surface_destroy) {}
  bool ok() const { return cairo_surface_status(surface_.get()) == CAIRO_STATUS_SUCCESS; }
  int width() const { return cairo_image_surface_get_width(surface_.get()); }
  int height() const { return cairo_image_surface_get_height(surface_.get()); }
  Pixel at(double x, double y) const {
    const int ix = static_cast<int>(std::floor(x));
    const int iy = static_cast<int>(std::floor(y));
    const unsigned char* data = cairo_image_surface_get_data(surface_.get());
    const int stride = cairo_image_surface_get_stride(surface_.get());
    uint32_t v;
    std::memcpy(&v, data + static_cast<ptrdiff_t>(iy) * stride + static_cast<ptrdiff_t>(ix) * 4, 4);
    return {static_cast<int>((v >> 16) & 255), static_cast<int>((v >> 8) & 255),
            static_cast<int>(v & 255)};
  }

 private:
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface_;
};

namespace test_render {
std::string readAll(const std::string& file) {
  std::ifstream in(file);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}
}  // namespace test_render

std::string tempFile(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "hvg_render_test";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

// Asymmetric in x and y so that a flipped picture fails.
Grid sampleGrid() {
  return gridFromRows({
      "@......",
      "@@.....",
      "...@...",
      "...@..@",
      ".......",
  });
}

TEST(RenderTest, CellPixelsScalesToTheLongSide) {
  EXPECT_EQ(cellPixels(256, 256), 6);
  EXPECT_EQ(cellPixels(512, 100), 3);
  EXPECT_EQ(cellPixels(2000, 2000), 1);
  EXPECT_EQ(cellPixels(6000, 10), 1);
  EXPECT_EQ(cellPixels(10, 10), 40);
  EXPECT_EQ(cellPixels(1, 1), 40);
  DrawOptions o;
  o.maxPixels = 800;
  EXPECT_EQ(cellPixels(256, 256, o), 3);
}

TEST(RenderTest, MapCellsAreDrawnWithYDown) {
  const Grid grid = sampleGrid();
  Drawing d;
  d.grid = &grid;
  d.title = "map only";
  const std::string file = tempFile("map.png");
  writePng(d, file);
  const PictureGeometry geo = pictureGeometry(d);
  PngImage img(file);
  ASSERT_TRUE(img.ok());
  EXPECT_EQ(img.width(), geo.width);
  EXPECT_EQ(img.height(), geo.height);
  EXPECT_EQ(geo.cellPixels, 40);
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      const Pixel p = img.at(geo.originX + (x + 0.5) * geo.cellPixels,
                             geo.originY + (y + 0.5) * geo.cellPixels);
      if (grid.blocked(x, y)) {
        EXPECT_LT(p.r, 128) << "cell " << x << "," << y << " should be dark";
      } else {
        EXPECT_EQ(p.r, 255) << "cell " << x << "," << y << " should be white";
        EXPECT_EQ(p.g, 255);
        EXPECT_EQ(p.b, 255);
      }
    }
  }
}

bool dark(const Pixel& p) { return p.r < 128 && p.g < 128 && p.b < 128; }
bool white(const Pixel& p) { return p.r == 255 && p.g == 255 && p.b == 255; }

TEST(RenderTest, YUpDrawsRowZeroAtTheBottom) {
  const Grid grid = sampleGrid();
  Drawing d;
  d.grid = &grid;
  d.yUp = true;
  d.paths.push_back(finalPathLayer({{0, 0}, {0, 5}}, "up the left side"));
  const std::string file = tempFile("y_up.png");
  writePng(d, file);
  const PictureGeometry geo = pictureGeometry(d);
  EXPECT_TRUE(geo.yUp);
  PngImage img(file);
  ASSERT_TRUE(img.ok());
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x) {
      // Row y of the grid is picture row height - 1 - y of the map, from its top.
      const Pixel p = img.at(geo.pixelX(x + 0.5), geo.pixelY(y + 0.5));
      EXPECT_LT(geo.pixelY(y + 0.5), geo.originY + (grid.height() - y) * geo.cellPixels);
      if (grid.blocked(x, y))
        EXPECT_TRUE(dark(p)) << "cell " << x << "," << y;
      else
        EXPECT_TRUE(white(p)) << "cell " << x << "," << y;
    }
  // Cell (0, 0) is blocked, (0, 4) free: the top-left of the map is free, the bottom-left not.
  EXPECT_TRUE(white(img.at(geo.originX + 5, geo.originY + 5)));
  EXPECT_TRUE(dark(img.at(geo.originX + 5, geo.originY + 5 * geo.cellPixels - 5)));
}

TEST(RenderTest, InflatedCellsAreMarkedApart) {
  const Grid original = sampleGrid();
  Grid inflated = original;
  inflated.setBlocked(5, 0, true);
  inflated.setBlocked(6, 0, true);
  Drawing d;
  d.grid = &inflated;
  d.original = &original;
  for (const bool svg : {false, true}) {
    const std::string file = tempFile(svg ? "inflated.svg" : "inflated.png");
    if (svg) {
      writeSvg(d, file);
      const std::string text = test_render::readAll(file);
      // The inflated colour (0.78, 0.70, 0.70) fills the map's runs and the legend's swatch.
      size_t fills = 0;
      for (size_t at = text.find("rgb(78%,70%,70%)"); at != std::string::npos;
           at = text.find("rgb(78%,70%,70%)", at + 1))
        ++fills;
      EXPECT_EQ(fills, 2u);
      continue;
    }
    writePng(d, file);
    const PictureGeometry geo = pictureGeometry(d);
    PngImage img(file);
    ASSERT_TRUE(img.ok());
    const Pixel real = img.at(geo.pixelX(0.5), geo.pixelY(0.5));
    const Pixel added = img.at(geo.pixelX(5.5), geo.pixelY(0.5));
    EXPECT_TRUE(dark(real));
    EXPECT_FALSE(dark(added));
    EXPECT_FALSE(white(added));
    EXPECT_GT(added.r, added.b);  // a reddish grey
    EXPECT_TRUE(white(img.at(geo.pixelX(4.5), geo.pixelY(0.5))));
  }
}

TEST(RenderTest, AxesAreInCellsOrInMetres) {
  const Grid grid = sampleGrid();  // 7 x 5 cells of 40 pixels
  Drawing d;
  d.grid = &grid;
  // In cells: a tick every 2 cells (60 pixels at least), at x = 0, 2, 4, 6.
  const std::string cells = tempFile("axes_cells.png");
  writePng(d, cells);
  const PictureGeometry geo = pictureGeometry(d);
  const double below = geo.originY + 5 * geo.cellPixels + 2;
  PngImage a(cells);
  ASSERT_TRUE(a.ok());
  EXPECT_TRUE(dark(a.at(geo.pixelX(2), below)));
  EXPECT_TRUE(dark(a.at(geo.pixelX(4), below)));
  EXPECT_FALSE(dark(a.at(geo.pixelX(1.5), below)));
  // In metres, 0.05 m cells from x = 0.025 m: a tick every 0.1 m, at x = 0.1, 0.2, 0.3 m, which
  // are cells 1.5, 3.5, 5.5.
  d.frame = WorldFrame{0.025, 0.0, 0.05};
  const std::string metres = tempFile("axes_metres.png");
  writePng(d, metres);
  PngImage b(metres);
  ASSERT_TRUE(b.ok());
  const PictureGeometry geoM = pictureGeometry(d);
  EXPECT_TRUE(dark(b.at(geoM.pixelX(1.5), below)));
  EXPECT_TRUE(dark(b.at(geoM.pixelX(3.5), below)));
  EXPECT_FALSE(dark(b.at(geoM.pixelX(2), below)));
  // Without axes, nothing below the map but the background.
  DrawOptions bare;
  bare.showAxes = false;
  const std::string plain = tempFile("axes_none.png");
  writePng(d, plain, bare);
  PngImage c(plain);
  ASSERT_TRUE(c.ok());
  const PictureGeometry geoN = pictureGeometry(d, bare);
  EXPECT_FALSE(dark(c.at(geoN.pixelX(1.5), below)));
  EXPECT_LT(geoN.height, geoM.height);
}

TEST(RenderTest, PathsAndMarkersAreDrawnWhereTheyAre) {
  const Grid grid = sampleGrid();
  HvgGraph graph;
  graph.horizontal = {{2, 2}};
  graph.vertical = {{2, 2}};
  graph.vertices = {{0, 4}, {7, 0}, {5, 2}};
  graph.edges = {{0, 2}, {2, 1}};
  graph.scans = {{{0, 4}, {7, 4}}};
  Drawing d;
  d.grid = &grid;
  d.graph = &graph;
  d.paths.push_back(gridPathLayer({{0, 4}, {3, 4}, {7, 0}}, "grid"));
  d.paths.push_back(finalPathLayer({{0, 4}, {2, 4}, {2, 3}}, "final"));
  d.start = Point{0, 4};
  d.goal = Point{7, 0};
  d.notes = {"a note"};
  const std::string file = tempFile("paths.png");
  writePng(d, file);
  const PictureGeometry geo = pictureGeometry(d);
  PngImage img(file);
  ASSERT_TRUE(img.ok());
  auto at = [&](double x, double y) {
    return img.at(geo.originX + x * geo.cellPixels, geo.originY + y * geo.cellPixels);
  };
  // The final path is blue: the middle of its vertical segment x = 2, y 3..4.
  const Pixel blue = at(2.0, 3.5);
  EXPECT_GT(blue.b, 150);
  EXPECT_LT(blue.r, 100);
  // The grid path is orange: the middle of its diagonal (3,4)-(7,0).
  const Pixel diag = at(4.0, 3.0);
  EXPECT_GT(diag.r, 200);
  EXPECT_LT(diag.b, 100);
  // V_h at the convex corner (2, 2): a magenta disc on top of the V_v diamond.
  const Pixel vh = at(2.0, 2.0);
  EXPECT_GT(vh.r, 150);
  EXPECT_LT(vh.g, 100);
  EXPECT_GT(vh.b, 80);
  // Start green, goal red.
  const Pixel s = at(0.0, 4.0);
  EXPECT_GT(s.g, 120);
  EXPECT_LT(s.r, 100);
  const Pixel g = at(7.0, 0.0);
  EXPECT_GT(g.r, 180);
  EXPECT_LT(g.g, 100);
}

TEST(RenderTest, SvgIsAWholeDocument) {
  const Grid grid = sampleGrid();
  Drawing d;
  d.grid = &grid;
  d.paths.push_back(finalPathLayer({{0, 4}, {7, 4}}, "final"));
  const std::string file = tempFile("map.svg");
  writeSvg(d, file);
  std::ifstream in(file);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.rfind("<?xml", 0), 0u);
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find("</svg>"), std::string::npos);
  const PictureGeometry geo = pictureGeometry(d);
  EXPECT_NE(text.find("width=\"" + std::to_string(geo.width) + "px\""), std::string::npos);
}

TEST(RenderTest, ErrorsNameTheProblem) {
  const Grid grid = sampleGrid();
  Drawing none;
  EXPECT_THROW(writePng(none, tempFile("none.png")), Error);
  Drawing d;
  d.grid = &grid;
  try {
    writePng(d, "/nonexistent-folder/x.png");
    FAIL() << "expected hvg::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-folder/x.png"), std::string::npos);
  }
  EXPECT_THROW(writeSvg(d, "/nonexistent-folder/x.svg"), Error);
  const Grid empty;
  d.grid = &empty;
  EXPECT_THROW(writePng(d, tempFile("empty.png")), Error);
}

}  // namespace
}  // namespace hvg
