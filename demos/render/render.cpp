#include "render/render.h"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "hvg/util/error.h"

namespace hvg {
namespace {

constexpr double kMargin = 12.0;
constexpr double kFontSize = 14.0;
constexpr double kLineHeight = 20.0;
constexpr double kSwatch = 28.0;
constexpr double kMinCanvasWidth = 640.0;
constexpr int kMaxSurfaceSide = 32000;  // cairo's image surfaces stop at 32767 px
// Beyond this many rectangles an SVG map is embedded as an image instead (a 2000 x 2000 random
// map would take 40 MB as rectangles).
constexpr size_t kMaxVectorRuns = 40000;

const Rgb kBackground{0.95, 0.95, 0.95};
const Rgb kFree{1.0, 1.0, 1.0};
const Rgb kBlocked{0.27, 0.27, 0.29};
const Rgb kInflated{0.78, 0.70, 0.70};  // free in the map, blocked for the robot
const Rgb kScan{0.45, 0.72, 0.95};
const Rgb kEdge{0.45, 0.35, 0.60};
const Rgb kHorizontal{0.85, 0.10, 0.55};   // V_h: magenta discs
const Rgb kVertical{0.05, 0.62, 0.55};     // V_v: teal diamonds
const Rgb kGraphVertex{0.10, 0.10, 0.10};  // V_HVG: dark rings
const Rgb kStart{0.10, 0.70, 0.20};
const Rgb kGoal{0.90, 0.15, 0.15};
const Rgb kText{0.10, 0.10, 0.10};
constexpr double kAxisFontSize = 11.0;
constexpr double kTickLength = 5.0;
constexpr double kMinTickSpacing = 60.0;  // pixels between labelled ticks, at least
constexpr double kScanAlpha = 0.55;
constexpr double kEdgeAlpha = 0.25;

// One labelled tick of an axis, at a lattice coordinate.
struct Tick {
  double at = 0.0;
  std::string label;
};

struct Axis {
  std::vector<Tick> ticks;
  std::string caption;  // "x (m)", "y (cells)"
};

// Where things go on the canvas.
struct Layout {
  int cell = 1;          // pixels per cell
  double originX = 0.0;  // canvas position of the map's top-left corner
  double originY = 0.0;
  double mapWidth = 0.0;
  double mapHeight = 0.0;
  int rows = 0;      // the grid's height in cells
  bool yUp = false;  // lattice y = 0 at the bottom
  double legendY = 0.0;
  double width = 0.0;
  double height = 0.0;
  double unit = 1.0;  // base line width
  bool axes = false;
  Axis x;
  Axis y;
};

enum class Swatch { kNone, kLine, kThinAlpha, kDisc, kDiamond, kRing, kSquare };

struct LegendEntry {
  Swatch swatch = Swatch::kNone;
  Rgb color;
  double width = 1.0;
  double alpha = 1.0;
  std::string text;
};

struct CairoDeleter {
  void operator()(cairo_t* cr) const { cairo_destroy(cr); }
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
using CairoPtr = std::unique_ptr<cairo_t, CairoDeleter>;
using SurfacePtr = std::unique_ptr<cairo_surface_t, CairoDeleter>;

void setColor(cairo_t* cr, const Rgb& c, double alpha = 1.0) {
  cairo_set_source_rgba(cr, c.r, c.g, c.b, alpha);
}

void setFont(cairo_t* cr, bool bold) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, kFontSize);
}

std::string formatCount(const char* what, size_t n) {
  return std::string(what) + std::to_string(n);
}

// The smallest of 1, 2, 5 times a power of ten that is at least `least`.
double niceStep(double least) {
  const double p = std::pow(10.0, std::floor(std::log10(least)));
  for (const double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= least * (1 - 1e-12)) return m * p;
  return 10.0 * p;
}

// Ticks every nice step of world units (cells, or metres in a frame) along `cells` cells.
Axis makeAxis(int cells, int cellPixels, const std::optional<WorldFrame>& frame, bool isX) {
  Axis axis;
  const double perCell = frame ? frame->resolution : 1.0;
  const double origin = frame ? (isX ? frame->originX : frame->originY) : 0.0;
  axis.caption = std::string(isX ? "x" : "y") + (frame ? " (m)" : " (cells)");
  const double step = niceStep(std::max(1.0, kMinTickSpacing / cellPixels) * perCell);
  const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  const auto first = static_cast<long long>(std::ceil(origin / step - 1e-9));
  const auto last = static_cast<long long>(std::floor((origin + cells * perCell) / step + 1e-9));
  for (long long k = first; k <= last; ++k) {
    const double value = static_cast<double>(k) * step;
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, value == 0.0 ? 0.0 : value);
    axis.ticks.push_back(
        {std::clamp((value - origin) / perCell, 0.0, static_cast<double>(cells)), text});
  }
  return axis;
}

// Cells blocked in the planning grid but free in the original map.
bool inflated(const Drawing& d, int x, int y) {
  return d.original != nullptr && d.grid->blocked(x, y) && !d.original->blocked(x, y);
}

bool anyInflated(const Drawing& d) {
  if (d.original == nullptr) return false;
  for (int y = 0; y < d.grid->height(); ++y)
    for (int x = 0; x < d.grid->width(); ++x)
      if (inflated(d, x, y)) return true;
  return false;
}

std::vector<LegendEntry> legendEntries(const Drawing& d) {
  std::vector<LegendEntry> out;
  if (anyInflated(d)) out.push_back({Swatch::kSquare, kInflated, 1.0, 1.0, d.inflatedLabel});
  for (const PathLayer& layer : d.paths)
    if (!layer.label.empty())
      out.push_back({Swatch::kLine, layer.color, layer.width, 1.0, layer.label});
  if (d.graph != nullptr) {
    const HvgGraph& g = *d.graph;
    out.push_back(
        {Swatch::kThinAlpha, kScan, 0.8, kScanAlpha, formatCount("scans: ", g.scans.size())});
    out.push_back({Swatch::kDisc, kHorizontal, 1.0, 1.0,
                   formatCount("V_h (horizontal scans' corners): ", g.horizontal.size())});
    out.push_back({Swatch::kDiamond, kVertical, 1.0, 1.0,
                   formatCount("V_v (vertical scans' corners): ", g.vertical.size())});
    out.push_back({Swatch::kRing, kGraphVertex, 1.0, 1.0,
                   formatCount("V_HVG (graph vertices, s and g included): ", g.vertices.size())});
    out.push_back({Swatch::kThinAlpha, kEdge, 0.8, 2 * kEdgeAlpha,
                   formatCount("HVG visibility edges (the whole graph): ", g.edges.size())});
  }
  auto point = [&d](const Point& p) {
    char buf[160];
    if (d.frame)
      std::snprintf(buf, sizeof buf, "(%g, %g) = (%.10g, %.10g) m", p.x, p.y,
                    d.frame->originX + p.x * d.frame->resolution,
                    d.frame->originY + p.y * d.frame->resolution);
    else
      std::snprintf(buf, sizeof buf, "(%g, %g)", p.x, p.y);
    return std::string(buf);
  };
  if (d.start) out.push_back({Swatch::kDisc, kStart, 1.0, 1.0, "start " + point(*d.start)});
  if (d.goal) out.push_back({Swatch::kDisc, kGoal, 1.0, 1.0, "goal " + point(*d.goal)});
  for (const std::string& note : d.notes) out.push_back({Swatch::kNone, kText, 1.0, 1.0, note});
  return out;
}

// The widest text of `texts` at the current font.
double widest(cairo_t* cr, const std::vector<std::string>& texts) {
  double w = 0.0;
  cairo_text_extents_t ext;
  for (const std::string& t : texts) {
    cairo_text_extents(cr, t.c_str(), &ext);
    w = std::max(w, ext.x_advance);
  }
  return w;
}

Layout computeLayout(const Drawing& d, const std::vector<LegendEntry>& legend,
                     const DrawOptions& options) {
  Layout l;
  const Grid& grid = *d.grid;
  l.cell = cellPixels(grid.width(), grid.height(), options);
  l.mapWidth = static_cast<double>(grid.width()) * l.cell;
  l.mapHeight = static_cast<double>(grid.height()) * l.cell;
  l.rows = grid.height();
  l.yUp = d.yUp;
  l.unit = std::clamp(l.cell * 0.3, 1.0, 3.0);
  l.axes = options.showAxes;
  if (l.axes) {
    l.x = makeAxis(grid.width(), l.cell, d.frame, true);
    l.y = makeAxis(grid.height(), l.cell, d.frame, false);
  }

  // Measure the text on a scratch surface so that the canvas is wide enough for the legend.
  SurfacePtr scratch(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 8, 8));
  CairoPtr cr(cairo_create(scratch.get()));
  setFont(cr.get(), true);
  double textWidth = d.title.empty() ? 0.0 : widest(cr.get(), {d.title});
  setFont(cr.get(), false);
  for (const LegendEntry& e : legend) {
    const double indent = e.swatch == Swatch::kNone ? 0.0 : kSwatch + 8.0;
    textWidth = std::max(textWidth, indent + widest(cr.get(), {e.text}));
  }
  double left = 0.0;
  double below = 0.0;
  if (l.axes) {
    cairo_set_font_size(cr.get(), kAxisFontSize);
    std::vector<std::string> labels;
    for (const Tick& t : l.y.ticks) labels.push_back(t.label);
    left = kTickLength + 4.0 + widest(cr.get(), labels) + 6.0 + kAxisFontSize + 4.0;
    below = kTickLength + 4.0 + kAxisFontSize + 6.0 + kAxisFontSize + 4.0;
  }

  const double titleHeight = d.title.empty() ? 0.0 : kLineHeight + 6.0;
  l.width = std::ceil(
      std::max({left + l.mapWidth + 2 * kMargin, textWidth + 2 * kMargin, kMinCanvasWidth}));
  l.originX =
      kMargin + left + std::floor(std::max(0.0, (l.width - 2 * kMargin - left - l.mapWidth) / 2));
  l.originY = kMargin + titleHeight;
  l.legendY = l.originY + l.mapHeight + below + kMargin;
  l.height = std::ceil(l.legendY + static_cast<double>(legend.size()) * kLineHeight + kMargin);
  if (l.width > kMaxSurfaceSide || l.height > kMaxSurfaceSide)
    throw Error("cannot draw a " + std::to_string(grid.width()) + "x" +
                std::to_string(grid.height()) + " map: the picture would exceed " +
                std::to_string(kMaxSurfaceSide) + " pixels");
  return l;
}

void checkSurface(cairo_surface_t* surface) {
  if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS)
    throw Error(std::string("cannot draw: ") +
                cairo_status_to_string(cairo_surface_status(surface)));
}

double px(const Layout& l, double x) { return l.originX + x * l.cell; }
double py(const Layout& l, double y) { return l.originY + (l.yUp ? l.rows - y : y) * l.cell; }
// The pixel row of the top edge of grid row y.
double rowTop(const Layout& l, int y) { return py(l, l.yUp ? y + 1 : y); }

enum class Cell { kOpen, kWall, kInflation };

Cell cellKind(const Drawing& d, int x, int y) {
  if (!d.grid->blocked(x, y)) return Cell::kOpen;
  return inflated(d, x, y) ? Cell::kInflation : Cell::kWall;
}

const Rgb& colorOf(Cell kind) {
  return kind == Cell::kOpen ? kFree : kind == Cell::kWall ? kBlocked : kInflated;
}

// The map as an image of `scale` pixels per cell, shown `l.cell / scale` times larger without
// smoothing. PNG: one pixel per cell, scaled by cairo. SVG (which cannot ask viewers not to
// smooth): the image at the picture's resolution.
void drawMapRaster(cairo_t* cr, const Drawing& d, const Layout& l, int scale) {
  const Grid& grid = *d.grid;
  SurfacePtr img(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, grid.width() * scale, grid.height() * scale));
  checkSurface(img.get());
  cairo_surface_flush(img.get());
  unsigned char* data = cairo_image_surface_get_data(img.get());
  const int stride = cairo_image_surface_get_stride(img.get());
  auto pack = [](const Rgb& c) {
    return (static_cast<uint32_t>(std::lround(c.r * 255)) << 16) |
           (static_cast<uint32_t>(std::lround(c.g * 255)) << 8) |
           static_cast<uint32_t>(std::lround(c.b * 255));
  };
  for (int row = 0; row < grid.height() * scale; ++row) {
    auto* pixels = reinterpret_cast<uint32_t*>(data + static_cast<ptrdiff_t>(row) * stride);
    const int y = l.yUp ? grid.height() - 1 - row / scale : row / scale;
    for (int x = 0; x < grid.width() * scale; ++x)
      pixels[x] = pack(colorOf(cellKind(d, x / scale, y)));
  }
  cairo_surface_mark_dirty(img.get());
  cairo_save(cr);
  cairo_translate(cr, l.originX, l.originY);
  cairo_scale(cr, static_cast<double>(l.cell) / scale, static_cast<double>(l.cell) / scale);
  cairo_set_source_surface(cr, img.get(), 0, 0);
  cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
  cairo_rectangle(cr, 0, 0, grid.width() * scale, grid.height() * scale);
  cairo_fill(cr);
  cairo_restore(cr);
}

// Runs of blocked cells in the rows of the map (the rectangles drawMapVector would draw).
size_t blockedRuns(const Grid& grid) {
  size_t runs = 0;
  for (int y = 0; y < grid.height(); ++y)
    for (int x = 0; x < grid.width(); ++x)
      runs += grid.blocked(x, y) && (x == 0 || !grid.blocked(x - 1, y));
  return runs;
}

// The rectangles of the runs of cells of one kind in the rows of the map, filled at once.
void fillRuns(cairo_t* cr, const Drawing& d, const Layout& l, Cell kind) {
  const Grid& grid = *d.grid;
  for (int y = 0; y < grid.height(); ++y) {
    int x = 0;
    while (x < grid.width()) {
      if (cellKind(d, x, y) != kind) {
        ++x;
        continue;
      }
      int end = x;
      while (end < grid.width() && cellKind(d, end, y) == kind) ++end;
      cairo_rectangle(cr, px(l, x), rowTop(l, y), static_cast<double>(end - x) * l.cell, l.cell);
      x = end;
    }
  }
  setColor(cr, colorOf(kind));
  cairo_fill(cr);
}

// The map as rectangles: one per run of blocked (and of inflated) cells in a row (for SVG).
void drawMapVector(cairo_t* cr, const Drawing& d, const Layout& l) {
  setColor(cr, kFree);
  cairo_rectangle(cr, l.originX, l.originY, l.mapWidth, l.mapHeight);
  cairo_fill(cr);
  fillRuns(cr, d, l, Cell::kWall);
  if (d.original != nullptr) fillRuns(cr, d, l, Cell::kInflation);
}

// Ticks and labels under the map and left of it, with the axes' captions.
void drawAxes(cairo_t* cr, const Layout& l) {
  if (!l.axes) return;
  cairo_set_font_size(cr, kAxisFontSize);
  setColor(cr, kText);
  cairo_set_line_width(cr, 1.0);
  const double bottom = l.originY + l.mapHeight;
  cairo_text_extents_t ext;
  for (const Tick& t : l.x.ticks) {
    const double x = std::round(px(l, t.at)) + 0.5;
    cairo_move_to(cr, x, bottom);
    cairo_line_to(cr, x, bottom + kTickLength);
    cairo_stroke(cr);
    cairo_text_extents(cr, t.label.c_str(), &ext);
    cairo_move_to(cr, x - ext.x_advance / 2, bottom + kTickLength + 4.0 + kAxisFontSize);
    cairo_show_text(cr, t.label.c_str());
  }
  double labelsLeft = l.originX - kTickLength - 4.0;
  for (const Tick& t : l.y.ticks) {
    const double y = std::round(py(l, t.at)) + 0.5;
    cairo_move_to(cr, l.originX, y);
    cairo_line_to(cr, l.originX - kTickLength, y);
    cairo_stroke(cr);
    cairo_text_extents(cr, t.label.c_str(), &ext);
    labelsLeft = std::min(labelsLeft, l.originX - kTickLength - 4.0 - ext.x_advance);
    cairo_move_to(cr, l.originX - kTickLength - 4.0 - ext.x_advance, y + kAxisFontSize * 0.35);
    cairo_show_text(cr, t.label.c_str());
  }
  cairo_text_extents(cr, l.x.caption.c_str(), &ext);
  cairo_move_to(cr, l.originX + (l.mapWidth - ext.x_advance) / 2,
                bottom + kTickLength + 10.0 + 2 * kAxisFontSize);
  cairo_show_text(cr, l.x.caption.c_str());
  cairo_text_extents(cr, l.y.caption.c_str(), &ext);
  cairo_save(cr);
  cairo_move_to(cr, labelsLeft - 6.0, l.originY + (l.mapHeight + ext.x_advance) / 2);
  cairo_rotate(cr, -M_PI / 2);
  cairo_show_text(cr, l.y.caption.c_str());
  cairo_restore(cr);
}

void polyline(cairo_t* cr, const Layout& l, const Path& path) {
  for (size_t i = 0; i < path.size(); ++i) {
    if (i == 0)
      cairo_move_to(cr, px(l, path[i].x), py(l, path[i].y));
    else
      cairo_line_to(cr, px(l, path[i].x), py(l, path[i].y));
  }
}

void disc(cairo_t* cr, double x, double y, double r) {
  cairo_new_sub_path(cr);
  cairo_arc(cr, x, y, r, 0, 2 * M_PI);
}

void diamond(cairo_t* cr, double x, double y, double r) {
  cairo_move_to(cr, x, y - r);
  cairo_line_to(cr, x + r, y);
  cairo_line_to(cr, x, y + r);
  cairo_line_to(cr, x - r, y);
  cairo_close_path(cr);
}

void drawGraph(cairo_t* cr, const HvgGraph& g, const Layout& l, const DrawOptions& options) {
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  if (options.showEdges && !g.edges.empty()) {
    for (const auto& [a, b] : g.edges) {
      if (a >= g.vertices.size() || b >= g.vertices.size()) continue;
      cairo_move_to(cr, px(l, g.vertices[a].x), py(l, g.vertices[a].y));
      cairo_line_to(cr, px(l, g.vertices[b].x), py(l, g.vertices[b].y));
    }
    setColor(cr, kEdge, kEdgeAlpha);
    cairo_set_line_width(cr, 0.5 * l.unit);
    cairo_stroke(cr);
  }
  if (options.showScans && !g.scans.empty()) {
    for (const auto& [a, b] : g.scans) {
      cairo_move_to(cr, px(l, a.x), py(l, a.y));
      cairo_line_to(cr, px(l, b.x), py(l, b.y));
    }
    setColor(cr, kScan, kScanAlpha);
    cairo_set_line_width(cr, 0.5 * l.unit);
    cairo_stroke(cr);
  }
}

void drawCorners(cairo_t* cr, const HvgGraph& g, const Layout& l) {
  const double small = std::clamp(l.cell * 0.45, 1.0, 7.0);
  for (const Vertex& v : g.vertical) diamond(cr, px(l, v.x), py(l, v.y), small * 1.35);
  setColor(cr, kVertical);
  cairo_fill(cr);
  for (const Vertex& v : g.horizontal) disc(cr, px(l, v.x), py(l, v.y), small * 0.8);
  setColor(cr, kHorizontal);
  cairo_fill(cr);
  const double big = std::clamp(l.cell * 0.75, 1.5, 12.0);
  for (const Point& p : g.vertices) disc(cr, px(l, p.x), py(l, p.y), big);
  setColor(cr, kGraphVertex);
  cairo_set_line_width(cr, std::clamp(0.15 * l.cell, 0.5, 1.8));
  cairo_stroke(cr);
}

void drawSwatch(cairo_t* cr, const LegendEntry& e, double x, double y, const Layout& l) {
  const double mid = y - kFontSize * 0.35;
  switch (e.swatch) {
    case Swatch::kNone:
      return;
    case Swatch::kLine:
    case Swatch::kThinAlpha:
      cairo_move_to(cr, x, mid);
      cairo_line_to(cr, x + kSwatch, mid);
      setColor(cr, e.color, e.alpha);
      cairo_set_line_width(cr, std::max(1.0, e.width * std::max(l.unit, 1.5)));
      cairo_stroke(cr);
      return;
    case Swatch::kDisc:
      disc(cr, x + kSwatch / 2, mid, 5.0);
      setColor(cr, e.color);
      cairo_fill(cr);
      return;
    case Swatch::kDiamond:
      diamond(cr, x + kSwatch / 2, mid, 6.0);
      setColor(cr, e.color);
      cairo_fill(cr);
      return;
    case Swatch::kRing:
      disc(cr, x + kSwatch / 2, mid, 7.0);
      setColor(cr, e.color);
      cairo_set_line_width(cr, 1.5);
      cairo_stroke(cr);
      return;
    case Swatch::kSquare:
      cairo_rectangle(cr, x + kSwatch / 2 - 7.0, mid - 7.0, 14.0, 14.0);
      setColor(cr, e.color);
      cairo_fill(cr);
      return;
  }
}

void drawAll(cairo_t* cr, const Drawing& d, const std::vector<LegendEntry>& legend, const Layout& l,
             const DrawOptions& options, bool vectorMap) {
  const Grid& grid = *d.grid;
  setColor(cr, kBackground);
  cairo_paint(cr);

  if (!d.title.empty()) {
    setFont(cr, true);
    setColor(cr, kText);
    cairo_move_to(cr, kMargin, kMargin + kFontSize);
    cairo_show_text(cr, d.title.c_str());
  }

  if (!vectorMap)
    drawMapRaster(cr, d, l, 1);
  else if (blockedRuns(grid) <= kMaxVectorRuns)
    drawMapVector(cr, d, l);
  else
    drawMapRaster(cr, d, l, l.cell);
  drawAxes(cr, l);
  // The border: everything outside the map is blocked.
  cairo_rectangle(cr, l.originX - 0.5, l.originY - 0.5, l.mapWidth + 1, l.mapHeight + 1);
  setColor(cr, kBlocked);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);

  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  if (d.graph != nullptr) drawGraph(cr, *d.graph, l, options);
  // The corners under the paths: on small scales they would hide them.
  if (d.graph != nullptr && options.showCorners) drawCorners(cr, *d.graph, l);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  for (const PathLayer& layer : d.paths) {
    if (layer.path.size() < 2) continue;
    polyline(cr, l, layer.path);
    setColor(cr, layer.color);
    cairo_set_line_width(cr, layer.width * l.unit);
    cairo_stroke(cr);
  }

  const double endRadius = std::clamp(l.cell * 1.2, 6.0, 14.0);
  auto mark = [&](const Point& p, const Rgb& c) {
    disc(cr, px(l, p.x), py(l, p.y), endRadius);
    setColor(cr, c);
    cairo_fill_preserve(cr);
    setColor(cr, kFree);
    cairo_set_line_width(cr, 1.5);
    cairo_stroke(cr);
  };
  if (d.start) mark(*d.start, kStart);
  if (d.goal) mark(*d.goal, kGoal);

  setFont(cr, false);
  double y = l.legendY + kFontSize;
  for (const LegendEntry& e : legend) {
    drawSwatch(cr, e, kMargin, y, l);
    const double indent = e.swatch == Swatch::kNone ? 0.0 : kSwatch + 8.0;
    setColor(cr, kText);
    cairo_move_to(cr, kMargin + indent, y);
    cairo_show_text(cr, e.text.c_str());
    y += kLineHeight;
  }
}

void checkDrawing(const Drawing& d, const std::string& file) {
  if (d.grid == nullptr) throw Error("cannot draw " + file + ": the drawing has no grid");
  if (d.grid->empty()) throw Error("cannot draw " + file + ": the grid is empty");
}

void checkStatus(cairo_status_t status, const std::string& file, const char* what) {
  if (status != CAIRO_STATUS_SUCCESS)
    throw Error(std::string("cannot write ") + what + " file " + file + ": " +
                cairo_status_to_string(status));
}

}  // namespace

PathLayer gridPathLayer(Path path, std::string label) {
  return {std::move(path), std::move(label), Rgb{0.96, 0.55, 0.10}, 1.0};
}

PathLayer finalPathLayer(Path path, std::string label) {
  return {std::move(path), std::move(label), Rgb{0.10, 0.35, 0.85}, 2.5};
}

int cellPixels(int width, int height, const DrawOptions& options) {
  const int longSide = std::max({width, height, 1});
  const int fit = std::max(1, options.maxPixels / longSide);
  return std::clamp(fit, 1, std::max(1, options.maxCellPixels));
}

PictureGeometry pictureGeometry(const Drawing& drawing, const DrawOptions& options) {
  checkDrawing(drawing, "a picture");
  const Layout l = computeLayout(drawing, legendEntries(drawing), options);
  return {static_cast<int>(l.width),
          static_cast<int>(l.height),
          l.cell,
          l.originX,
          l.originY,
          l.yUp,
          l.rows};
}

void writePng(const Drawing& drawing, const std::string& file, const DrawOptions& options) {
  checkDrawing(drawing, file);
  const std::vector<LegendEntry> legend = legendEntries(drawing);
  const Layout l = computeLayout(drawing, legend, options);
  SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(l.width),
                                                static_cast<int>(l.height)));
  checkStatus(cairo_surface_status(surface.get()), file, "PNG");
  {
    CairoPtr cr(cairo_create(surface.get()));
    drawAll(cr.get(), drawing, legend, l, options, false);
    checkStatus(cairo_status(cr.get()), file, "PNG");
  }
  checkStatus(cairo_surface_write_to_png(surface.get(), file.c_str()), file, "PNG");
}

void writeSvg(const Drawing& drawing, const std::string& file, const DrawOptions& options) {
  checkDrawing(drawing, file);
  const std::vector<LegendEntry> legend = legendEntries(drawing);
  const Layout l = computeLayout(drawing, legend, options);
  SurfacePtr surface(cairo_svg_surface_create(file.c_str(), l.width, l.height));
  checkStatus(cairo_surface_status(surface.get()), file, "SVG");
  cairo_svg_surface_set_document_unit(surface.get(), CAIRO_SVG_UNIT_PX);
  {
    CairoPtr cr(cairo_create(surface.get()));
    drawAll(cr.get(), drawing, legend, l, options, true);
    checkStatus(cairo_status(cr.get()), file, "SVG");
  }
  cairo_surface_finish(surface.get());
  checkStatus(cairo_surface_status(surface.get()), file, "SVG");
}

}  // namespace hvg
