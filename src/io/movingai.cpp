#include "hvg/io/movingai.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <istream>
#include <sstream>
#include <string_view>

#include "hvg/util/error.h"
#include "read_file.h"

namespace hvg {

namespace {

constexpr int kMaxSide = 1 << 20;  // Grid's limits (docs/limits.md)
constexpr long long kMaxCells = 1LL << 31;

/// Splits text into lines ('\n', with a trailing '\r' removed) while counting line numbers.
class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text) {}
  /// The next line, or false at the end of the text.
  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    const size_t end = text_.find('\n', pos_);
    const size_t stop = end == std::string_view::npos ? text_.size() : end;
    line = text_.substr(pos_, stop - pos_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = end == std::string_view::npos ? text_.size() : end + 1;
    ++number_;
    return true;
  }
  int number() const { return number_; }

 private:
  std::string_view text_;
  size_t pos_ = 0;
  int number_ = 0;
};

bool isBlank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && isBlank(s.front())) s.remove_prefix(1);
  while (!s.empty() && isBlank(s.back())) s.remove_suffix(1);
  return s;
}

/// Splits on tabs when the line has one (the current flavour), else on runs of blanks.
std::vector<std::string_view> splitFields(std::string_view line) {
  std::vector<std::string_view> fields;
  if (line.find('\t') != std::string_view::npos) {
    size_t start = 0;
    while (true) {
      const size_t tab = line.find('\t', start);
      fields.push_back(trim(line.substr(start, tab == std::string_view::npos ? tab : tab - start)));
      if (tab == std::string_view::npos) break;
      start = tab + 1;
    }
    while (!fields.empty() && fields.back().empty()) fields.pop_back();  // trailing tabs
    return fields;
  }
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && isBlank(line[i])) ++i;
    const size_t start = i;
    while (i < line.size() && !isBlank(line[i])) ++i;
    if (i > start) fields.push_back(line.substr(start, i - start));
  }
  return fields;
}

std::string quoted(std::string_view s) {
  std::string out = "'";
  for (const char c : s.substr(0, 60)) {
    if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) >= 127) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x",
                    static_cast<unsigned>(static_cast<unsigned char>(c)));
      out += buf;
    } else {
      out += c;
    }
  }
  if (s.size() > 60) out += "...";
  return out + "'";
}

bool parseInt(std::string_view s, long long& value) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), value);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

bool parseDouble(std::string_view s, double& value) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), value);
  return r.ec == std::errc() && r.ptr == s.data() + s.size() && std::isfinite(value);
}

/// Cell kind of a MovingAI character: 0 free, 1 blocked, -1 unknown.
int cellKind(char c) {
  switch (c) {
    case '.':
    case 'G':
    case 'S':
      return 0;
    case '@':
    case 'O':
    case 'T':
    case 'W':
      return 1;
    default:
      return -1;
  }
}

std::string describeChar(char c) {
  const auto u = static_cast<unsigned char>(c);
  char buf[32];
  if (u >= 33 && u < 127)
    std::snprintf(buf, sizeof buf, "'%c'", c);
  else
    std::snprintf(buf, sizeof buf, "byte 0x%02x", static_cast<unsigned>(u));
  return buf;
}

Grid parseMapText(std::string_view text, const std::string& name) {
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos)
    throw ParseError(name, 0, "empty file, expected a MovingAI map header 'type octile'");
  LineReader lines(text);
  std::string_view line;
  long long width = -1;
  long long height = -1;
  int widthLine = 0;
  int heightLine = 0;
  bool sawType = false;
  bool sawMap = false;
  // Header: "type octile", then "height H" and "width W" (either order), then "map".
  while (lines.next(line)) {
    const std::vector<std::string_view> f = splitFields(line);
    const int n = lines.number();
    if (f.empty())
      throw ParseError(name, n,
                       "empty line in the header, expected 'type', 'height', 'width' or 'map'");
    if (!sawType) {
      if (f[0] != "type")
        throw ParseError(name, n,
                         "expected 'type octile' (a MovingAI map header), got " + quoted(line));
      if (f.size() != 2 || f[1] != "octile")
        throw ParseError(name, n, "expected 'type octile', got " + quoted(line));
      sawType = true;
      continue;
    }
    if (f[0] == "map") {
      if (f.size() != 1)
        throw ParseError(name, n, "expected 'map' alone on its line, got " + quoted(line));
      sawMap = true;
      break;
    }
    if (f[0] == "height" || f[0] == "width") {
      const bool isHeight = f[0] == "height";
      long long& value = isHeight ? height : width;
      int& where = isHeight ? heightLine : widthLine;
      if (value >= 0)
        throw ParseError(name, n,
                         "'" + std::string(f[0]) + "' given twice (first on line " +
                             std::to_string(where) + ")");
      if (f.size() != 2)
        throw ParseError(name, n,
                         "expected '" + std::string(f[0]) + " <integer>', got " + quoted(line));
      long long v = 0;
      if (!parseInt(f[1], v) || v < 0)
        throw ParseError(
            name, n, std::string(f[0]) + " must be a non-negative integer, got " + quoted(f[1]));
      if (v == 0) throw ParseError(name, n, "empty map: " + std::string(f[0]) + " is 0");
      if (v > kMaxSide)
        throw ParseError(name, n,
                         std::string(f[0]) + " " + std::to_string(v) +
                             " is larger than the maximum " + std::to_string(kMaxSide));
      value = v;
      where = n;
      continue;
    }
    if (f[0] == "type") throw ParseError(name, n, "'type' given twice");
    throw ParseError(name, n, "expected 'height <H>', 'width <W>' or 'map', got " + quoted(line));
  }
  if (!sawType)
    throw ParseError(name, lines.number() + 1,
                     "truncated header: expected 'type octile', 'height H', 'width W', 'map'");
  if (!sawMap || height < 0 || width < 0) {
    std::string missing;
    if (height < 0) missing += "'height H' ";
    if (width < 0) missing += "'width W' ";
    if (!sawMap) missing += "'map' ";
    throw ParseError(name, lines.number() + (sawMap ? 0 : 1),
                     "truncated header: missing " + missing.substr(0, missing.size() - 1));
  }
  if (width * height > kMaxCells)
    throw ParseError(name, std::max(widthLine, heightLine),
                     "map " + std::to_string(width) + " x " + std::to_string(height) + " has " +
                         std::to_string(width * height) +
                         " cells, more than the 2^31 (2147483648) supported");
  const int w = static_cast<int>(width);
  const int h = static_cast<int>(height);
  // First pass: check every row before allocating anything of the header's size.
  std::vector<std::string_view> rows;
  const int firstRowLine = lines.number() + 1;
  while (static_cast<long long>(rows.size()) < height && lines.next(line)) {
    std::string_view row = line;
    while (!row.empty() && isBlank(row.back())) row.remove_suffix(1);
    const int y = static_cast<int>(rows.size());
    for (size_t x = 0; x < row.size() && x < static_cast<size_t>(w); ++x)
      if (cellKind(row[x]) < 0)
        throw ParseError(name, lines.number(),
                         "unknown map character " + describeChar(row[x]) + " in column " +
                             std::to_string(x + 1) + " of map row " + std::to_string(y) +
                             " (expected one of . G S @ O T W)");
    if (static_cast<long long>(row.size()) != width)
      throw ParseError(name, lines.number(),
                       "map row " + std::to_string(y) + " has " + std::to_string(row.size()) +
                           " characters, expected width " + std::to_string(w));
    rows.push_back(row);
  }
  if (static_cast<long long>(rows.size()) < height)
    throw ParseError(name, lines.number() + 1,
                     "truncated map: expected " + std::to_string(h) + " rows (height), found " +
                         std::to_string(rows.size()) + " (rows start on line " +
                         std::to_string(firstRowLine) + ")");
  while (lines.next(line))
    if (!trim(line).empty())
      throw ParseError(name, lines.number(),
                       "more map rows than the header's height " + std::to_string(h) +
                           " (or trailing text): " + quoted(line));
  Grid grid(w, h);
  for (int y = 0; y < h; ++y) {
    const std::string_view row = rows[static_cast<size_t>(y)];
    for (int x = 0; x < w; ++x)
      if (cellKind(row[static_cast<size_t>(x)]) == 1) grid.setBlocked(x, y, true);
  }
  return grid;
}

int checkedInt(std::string_view field, int index, const char* what, const std::string& name,
               int line) {
  long long v = 0;
  if (!parseInt(field, v) || v < -(1LL << 31) || v >= (1LL << 31))
    throw ParseError(name, line,
                     "field " + std::to_string(index) + " (" + what + ") must be an integer, got " +
                         quoted(field));
  return static_cast<int>(v);
}

std::vector<ScenarioQuery> parseScenarioText(std::string_view text, const std::string& name) {
  LineReader lines(text);
  std::string_view line;
  bool sawVersion = false;
  std::vector<ScenarioQuery> queries;
  while (lines.next(line)) {
    const int n = lines.number();
    const std::vector<std::string_view> f = splitFields(line);
    if (f.empty()) continue;  // blank lines (e.g. at the end) carry nothing
    if (!sawVersion) {
      double version = 0.0;
      if (f[0] != "version" || f.size() != 2)
        throw ParseError(name, n, "expected a scenario header 'version 1', got " + quoted(line));
      if (!parseDouble(f[1], version) || version != 1.0)
        throw ParseError(name, n, "unsupported scenario version " + quoted(f[1]) + " (expected 1)");
      sawVersion = true;
      continue;
    }
    if (f.size() != 9)
      throw ParseError(name, n,
                       "expected 9 fields (bucket, map, width, height, start x, start y, goal x, "
                       "goal y, optimal length), got " +
                           std::to_string(f.size()));
    ScenarioQuery q;
    q.line = n;
    q.bucket = checkedInt(f[0], 1, "bucket", name, n);
    q.map = std::string(f[1]);
    q.width = checkedInt(f[2], 3, "map width", name, n);
    q.height = checkedInt(f[3], 4, "map height", name, n);
    q.startX = checkedInt(f[4], 5, "start x", name, n);
    q.startY = checkedInt(f[5], 6, "start y", name, n);
    q.goalX = checkedInt(f[6], 7, "goal x", name, n);
    q.goalY = checkedInt(f[7], 8, "goal y", name, n);
    if (q.width <= 0 || q.height <= 0)
      throw ParseError(name, n,
                       "map size " + std::to_string(q.width) + " x " + std::to_string(q.height) +
                           " must be positive");
    if (!parseDouble(f[8], q.optimalLength) || q.optimalLength < 0)
      throw ParseError(
          name, n, "field 9 (optimal length) must be a non-negative number, got " + quoted(f[8]));
    queries.push_back(std::move(q));
  }
  if (!sawVersion) throw ParseError(name, 0, "empty scenario file, expected 'version 1'");
  return queries;
}

// The parsers refuse a file whose first byte is neither a blank, a line end nor the first of
// their header's first word ("type" for maps, "version" for scenarios; blank lines come first in a
// scenario only): such a start is all they need to say what is wrong.
bool refusesAsMap(std::string_view start) {
  if (start.empty() || isBlank(start[0]) || start[0] == '\n') return false;
  const std::string_view word = start.substr(0, 4);
  return word != std::string_view("type").substr(0, word.size());
}

bool refusesAsScenario(std::string_view start) {
  return !start.empty() && !isBlank(start[0]) && start[0] != '\n' && start[0] != 'v';
}

}  // namespace

Grid io_detail::parseMovingAiMapText(std::string_view text, const std::string& sourceName) {
  return parseMapText(text, sourceName);
}

Grid readMovingAiMap(const std::string& path) {
  return parseMapText(io_detail::readWholeFile(path, io_detail::kMaxMapFileBytes, refusesAsMap),
                      path);
}

Grid parseMovingAiMap(std::istream& in, const std::string& sourceName) {
  return parseMapText(io_detail::readWholeStream(in, sourceName, io_detail::kMaxMapFileBytes),
                      sourceName);
}

void writeMovingAiMap(const Grid& grid, const std::string& path) {
  std::string text = "type octile\nheight " + std::to_string(grid.height()) + "\nwidth " +
                     std::to_string(grid.width()) + "\nmap\n";
  text.reserve(text.size() +
               static_cast<size_t>(grid.width() + 1) * static_cast<size_t>(grid.height()));
  text += grid.toString();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw Error("cannot write map file '" + path + "': " + std::strerror(errno));
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) throw Error("cannot write map file '" + path + "': write failed");
}

std::vector<ScenarioQuery> readScenario(const std::string& path) {
  return parseScenarioText(
      io_detail::readWholeFile(path, io_detail::kMaxMapFileBytes, refusesAsScenario), path);
}

std::vector<ScenarioQuery> parseScenario(std::istream& in, const std::string& sourceName) {
  return parseScenarioText(io_detail::readWholeStream(in, sourceName, io_detail::kMaxMapFileBytes),
                           sourceName);
}

void checkScenario(const std::vector<ScenarioQuery>& queries, const Grid& grid,
                   const std::string& sourceName) {
  const auto cell = [](int x, int y) {
    return "(" + std::to_string(x) + ", " + std::to_string(y) + ")";
  };
  for (const ScenarioQuery& q : queries) {
    if (q.width != grid.width() || q.height != grid.height())
      throw ParseError(sourceName, q.line,
                       "scenario map size " + std::to_string(q.width) + " x " +
                           std::to_string(q.height) + " does not match the map's " +
                           std::to_string(grid.width()) + " x " + std::to_string(grid.height()));
    const char* names[2] = {"start", "goal"};
    const int xs[2] = {q.startX, q.goalX};
    const int ys[2] = {q.startY, q.goalY};
    for (int i = 0; i < 2; ++i) {
      if (xs[i] < 0 || ys[i] < 0 || xs[i] >= grid.width() || ys[i] >= grid.height())
        throw ParseError(sourceName, q.line,
                         std::string(names[i]) + " cell " + cell(xs[i], ys[i]) +
                             " is outside the " + std::to_string(grid.width()) + " x " +
                             std::to_string(grid.height()) + " map");
      if (grid.blocked(xs[i], ys[i]))
        throw ParseError(sourceName, q.line,
                         std::string(names[i]) + " cell " + cell(xs[i], ys[i]) + " is blocked");
    }
  }
}

}  // namespace hvg
