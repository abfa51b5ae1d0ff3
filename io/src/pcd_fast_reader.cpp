// Fast PCD path: mmap, header parsed by hand, binary rows copied field by field, ascii rows parsed with
// std::from_chars (float fields as float, as PCL does), chunks of rows in parallel.
#include "pcd_fast_reader.h"

#include <cctype>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <string_view>
#include <vector>

#include "mapped_file.h"
#include "pcd_values.h"
#include "simple_decimal.h"
#include "spacecurve/common/parallel_tasks.h"
#include "text_chunks.h"

namespace spacecurve::io::detail {
namespace {

bool blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

std::vector<std::string_view> tokens(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && blank(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !blank(line[i])) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

bool count(std::string_view t, std::uint64_t& v) {
  if (t.empty() || t.size() > 12) return false;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  return ec == std::errc() && end == t.data() + t.size();
}

// One coordinate token as PCL reads it: "nan" in any case is NaN; float fields parse as float.
// A number, or a hole (inf, nan) that the caller drops and counts.
bool isValue(NumberStatus status) {
  return status == NumberStatus::kOk || status == NumberStatus::kNonFinite;
}

bool coordinate(std::string_view t, bool is_float, double& v) {
  if (t.size() == 3 && (t[0] == 'n' || t[0] == 'N') && (t[1] == 'a' || t[1] == 'A') &&
      (t[2] == 'n' || t[2] == 'N')) {
    v = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  const char* a = t.data();
  const char* b = a + t.size();
  if (a < b && *a == '+') {  // from_chars takes no '+'; one sign only ("+-52e0" read as -52: fuzz_ascii_pcd)
    ++a;
    if (a < b && (*a == '-' || *a == '+')) return false;
  }
  // The common plain decimals by the quick parser, the rest by the text reader's grammar (number_text.h).
  if (is_float) {
    float f = 0;
    const bool ok = parseSimpleDecimal(a, b, f) || isValue(parseNumberText(t, f));
    v = f;
    return ok;
  }
  return parseSimpleDecimal(a, b, v) || isValue(parseNumberText(t, v));
}

struct Axis {
  std::size_t offset = 0;  // bytes into a binary row
  std::size_t token = 0;   // token index in an ascii row
  bool is_float = true;
};

// x, y, z of every binary row into `out` (which has one slot per row, not yet touched: each block's
// thread first-touches its part), blocks of rows in parallel; returns the rows with a non-finite value.
std::size_t convertBinary(const char* body, std::size_t step, const Axis (&axes)[3], Points3& out) {
  constexpr std::size_t kBlock = 1 << 16;
  const std::size_t n = out.size(), blocks = (n + kBlock - 1) / kBlock;
  std::vector<std::size_t> non_finite(blocks, 0);
  // Below 2^21 rows (a few tens of ms) one thread: a helper saves less than it costs. Measured on the quiet
  // 2-core VM at 1e6 rows: 25 ms on one thread, 44-66 ms on two (the kernel's TLB shootdowns between the two
  // threads' page faults, smp_call_function_many_cond in perf); from 3e6 rows two threads win (24-32 ms
  // against 49-57 ms).
  parallelTasks(blocks, n < (std::size_t{1} << 21) ? 1 : 0, [&](std::size_t b) {
    const std::size_t end = std::min(n, (b + 1) * kBlock);
    std::size_t bad = 0;
    for (std::size_t i = b * kBlock; i < end; ++i) {
      const char* row = body + i * step;
      Eigen::Vector3d& p = out[i];
      for (int a = 0; a < 3; ++a) {
        if (axes[a].is_float) {
          float f;
          std::memcpy(&f, row + axes[a].offset, sizeof f);
          p[a] = f;
        } else {
          std::memcpy(&p[a], row + axes[a].offset, sizeof(double));
        }
      }
      bad += !std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]);
    }
    non_finite[b] = bad;
  });
  std::size_t total = 0;
  for (const std::size_t b : non_finite) total += b;
  return total;
}

// TYPE, SIZE and COUNT of every field, for the values other than x, y, z (checked, not kept).
struct FieldType {
  char type;
  unsigned size;
  std::uint64_t count;
};

// One ascii row (leading blanks skipped) into `p`: false unless it holds exactly `tokens` values, the x,
// y, z ones parse and the others are values of their field's type (pcd_values.h).
bool asciiRow(std::string_view line, const Axis (&axes)[3], const std::vector<FieldType>& fields,
              std::size_t tokens, Eigen::Vector3d& p) {
  std::size_t k = 0, at = 0, field = 0;
  std::uint64_t within = 0;  // values of `field` seen
  int done = 0;
  while (at < line.size()) {
    while (at < line.size() && blank(line[at])) ++at;
    if (at == line.size()) break;
    const std::size_t start = at;
    while (at < line.size() && !blank(line[at])) ++at;
    if (k >= tokens) return false;
    bool axis = false;
    for (int a = 0; a < 3; ++a)
      if (axes[a].token == k) {
        if (!coordinate(line.substr(start, at - start), axes[a].is_float, p[a])) return false;
        ++done;
        axis = true;
      }
    const FieldType& f = fields[field];
    if (!axis && !pcdValueOk(line.substr(start, at - start), f.type, f.size)) return false;
    if (++within == f.count) {
      ++field;
      within = 0;
    }
    ++k;
  }
  return k == tokens && done == 3;
}

// The first out.size() non-empty lines from `pos` on as ascii rows (empty lines skipped, as PCL does; a
// line of white space, "\r" alone included, is a row of zeros to PCL and irregular here, as in the checked
// path): the body cut into chunks at line ends, threads count each chunk's non-blank lines, the counts give
// each chunk its first row (a prefix sum), threads parse their chunks. False if a row is irregular (a
// comment, the wrong number of values) or rows are missing: the caller leaves the file to the checked PCL
// path.
bool parseAscii(std::string_view text, std::size_t pos, const Axis (&axes)[3],
                const std::vector<FieldType>& fields, std::size_t tokens, Points3& out) {
  const std::size_t n = out.size();
  const std::vector<TextChunk> chunks = cutIntoChunks(text, pos, kTextChunkBytes);
  const auto firstNonBlank = [](std::string_view line) {
    std::size_t first = 0;
    while (first < line.size() && blank(line[first])) ++first;
    return first;
  };
  // forEachLine drops a line's final '\r': an empty view followed by one was the line "\r".
  const char* const text_end = text.data() + text.size();
  const auto empty = [text_end](std::string_view line) {
    return line.empty() && !(line.data() < text_end && *line.data() == '\r');
  };
  std::vector<std::size_t> slot(chunks.size() + 1, 0);
  parallelTasks(chunks.size(), 0, [&](std::size_t c) {
    std::size_t rows = 0;
    forEachLine(text, chunks[c].begin, chunks[c].end, 0, [&](std::string_view line, std::size_t) {
      rows += !empty(line);
      return true;
    });
    slot[c + 1] = rows;
  });
  for (std::size_t c = 0; c < chunks.size(); ++c) slot[c + 1] += slot[c];
  if (slot.back() < n) return false;
  std::atomic<bool> bad{false};
  parallelTasks(chunks.size(), 0, [&](std::size_t c) {
    std::size_t row = slot[c];
    if (row >= n) return;
    forEachLine(text, chunks[c].begin, chunks[c].end, 0, [&](std::string_view line, std::size_t) {
      if (empty(line)) return true;
      if (row == n) return false;  // past the last point: not read, as PCL does
      const std::size_t first = firstNonBlank(line);
      if (first == line.size() || line[first] == '#' ||
          !asciiRow(line.substr(first), axes, fields, tokens, out[row])) {
        bad = true;
        return false;
      }
      ++row;
      return true;
    });
  });
  return !bad;
}

using HeaderKeys = std::map<std::string_view, std::vector<std::string_view>>;

// The header's keyword lines up to DATA, each keyword once, with their values; `pos` is then at the body.
// None for anything unusual (a line starting with white space, a CR-only line, an unknown or repeated
// keyword): that is for the checked PCL path, whose header check gives the exact error.
std::optional<HeaderKeys> headerKeys(std::string_view text, std::size_t& pos) {
  HeaderKeys keys;
  static const std::vector<std::string_view> kKeywords{"VERSION", "FIELDS", "SIZE",      "TYPE",   "COUNT",
                                                       "WIDTH",   "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
  for (int lines = 0; keys.count("DATA") == 0;) {  // comment lines do not count: a header may hold many
    if (pos >= text.size() || lines > 1000) return std::nullopt;
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) return std::nullopt;
    const std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    if (line.empty() || line[0] == '#') continue;
    ++lines;
    if (std::isspace(static_cast<unsigned char>(line[0]))) return std::nullopt;
    const auto t = tokens(line);
    if (t.empty()) return std::nullopt;
    if (std::find(kKeywords.begin(), kKeywords.end(), t[0]) == kKeywords.end() || keys.count(t[0]))
      return std::nullopt;
    keys[t[0]] = std::vector<std::string_view>(t.begin() + 1, t.end());
  }
  for (const char* required : {"FIELDS", "SIZE", "TYPE", "WIDTH"})
    if (keys.count(required) == 0) return std::nullopt;
  return keys;
}

// What every row holds, from FIELDS, SIZE, TYPE and COUNT: its bytes (binary), its values (ascii), each
// field's type and where x, y and z are.
struct RowLayout {
  std::uint64_t step = 0, tokens = 0;
  std::vector<FieldType> fields;
  Axis axes[3];
};

std::optional<RowLayout> rowLayout(HeaderKeys& keys) {
  const auto& names = keys["FIELDS"];
  const std::size_t fields = names.size();
  std::vector<std::string_view> counts =
      keys.count("COUNT") ? keys["COUNT"] : std::vector<std::string_view>(fields, "1");
  if (fields == 0 || keys["SIZE"].size() != fields || keys["TYPE"].size() != fields ||
      counts.size() != fields)
    return std::nullopt;
  RowLayout row;
  bool found[3] = {false, false, false};
  for (std::size_t f = 0; f < fields; ++f) {
    std::uint64_t size = 0, n = 0;
    const std::string_view type = keys["TYPE"][f];
    if (!count(keys["SIZE"][f], size) || (size != 1 && size != 2 && size != 4 && size != 8))
      return std::nullopt;
    if (type != "F" && type != "I" && type != "U") return std::nullopt;
    if (type == "F" && size != 4 && size != 8) return std::nullopt;
    if (!count(counts[f], n) || n == 0 || n > (1u << 20)) return std::nullopt;
    for (int a = 0; a < 3; ++a)
      if (!found[a] && names[f] == std::string_view("xyz" + a, 1)) {
        if (type != "F" || (size != 4 && size != 8) || n != 1) return std::nullopt;
        row.axes[a] = {static_cast<std::size_t>(row.step), static_cast<std::size_t>(row.tokens), size == 4};
        found[a] = true;
      }
    row.step += size * n;
    row.tokens += n;
    if (row.tokens > (1u << 24)) return std::nullopt;  // the checked path names it
    row.fields.push_back(FieldType{type[0], static_cast<unsigned>(size), n});
  }
  if (!found[0] || !found[1] || !found[2]) return std::nullopt;
  return row;
}

// WIDTH x HEIGHT (at most 2^36), which POINTS, where given, must state.
std::optional<std::uint64_t> pointCount(HeaderKeys& keys) {
  std::uint64_t width = 0, height = 1;
  if (keys["WIDTH"].size() != 1 || !count(keys["WIDTH"][0], width)) return std::nullopt;
  if (keys.count("HEIGHT") && (keys["HEIGHT"].size() != 1 || !count(keys["HEIGHT"][0], height)))
    return std::nullopt;
  if (width == 0 || height == 0 || width > (1ull << 36) / height) return std::nullopt;
  const std::uint64_t points = width * height;
  if (keys.count("POINTS")) {
    std::uint64_t stated = 0;
    if (keys["POINTS"].size() != 1 || !count(keys["POINTS"][0], stated) || stated != points)
      return std::nullopt;
  }
  return points;
}

// VIEWPOINT's origin into `viewpoint` where it is not zero; false for a malformed VIEWPOINT line.
bool readViewpoint(HeaderKeys& keys, std::optional<Eigen::Vector3d>& viewpoint) {
  if (keys.count("VIEWPOINT") == 0) return true;
  const auto& v = keys["VIEWPOINT"];
  if (v.size() != 7) return false;
  Eigen::Vector3d origin;
  for (int a = 0; a < 3; ++a)
    if (!coordinate(v[static_cast<std::size_t>(a)], true, origin[a]) || !std::isfinite(origin[a]))
      return false;
  if (origin.squaredNorm() > 0) viewpoint = origin;
  return true;
}

// The rows' x, y, z and how many of them hold a non-finite value.
struct Body {
  Points3 raw;
  std::size_t non_finite = 0;
};

// The body from `pos` on, binary or ascii (binary_compressed: PCL); none where it is irregular. The body
// must prove the header before anything is allocated from it (division: no product can wrap).
std::optional<Body> readBody(std::string_view text, std::size_t pos, std::string_view data,
                             std::uint64_t points, const RowLayout& row) {
  if (data != "binary" && data != "ascii") return std::nullopt;
  const std::uint64_t bytes = text.size() - pos;
  if (data == "binary" && points > bytes / row.step) return std::nullopt;
  // An ascii row of `row.tokens` values takes at least 2 bytes a value (a digit and a blank or '\n').
  if (data == "ascii" && points > (bytes + 1) / (2 * row.tokens)) return std::nullopt;
  Body body;
  body.raw.resize(
      static_cast<std::size_t>(points));  // not touched yet: the threads that convert first-touch it
  if (data == "binary") {
    body.non_finite =
        convertBinary(text.data() + pos, static_cast<std::size_t>(row.step), row.axes, body.raw);
  } else {
    if (!parseAscii(text, pos, row.axes, row.fields, static_cast<std::size_t>(row.tokens), body.raw))
      return std::nullopt;
    body.non_finite = static_cast<std::size_t>(std::count_if(
        body.raw.begin(), body.raw.end(), [](const Eigen::Vector3d& p) { return !p.allFinite(); }));
  }
  return body;
}

}  // namespace

std::optional<PointSet> readPcdFast(const std::string& path) {
  const MappedFile file(path);
  const std::string_view text = file.text();
  if (text.empty()) return std::nullopt;
  std::size_t pos = 0;
  std::optional<HeaderKeys> keys = headerKeys(text, pos);
  if (!keys) return std::nullopt;
  const std::optional<RowLayout> row = rowLayout(*keys);
  if (!row) return std::nullopt;
  const std::optional<std::uint64_t> points = pointCount(*keys);
  if (!points) return std::nullopt;
  std::optional<Eigen::Vector3d> viewpoint;
  if (!readViewpoint(*keys, viewpoint)) return std::nullopt;
  const auto& data = (*keys)["DATA"];
  if (data.size() != 1) return std::nullopt;
  std::optional<Body> body = readBody(text, pos, data[0], *points, *row);
  if (!body) return std::nullopt;
  const std::size_t n = body->raw.size(), non_finite = body->non_finite;
  if (non_finite == n) return std::nullopt;  // the PCL path reports "no finite points"
  Points3& raw = body->raw;
  if (non_finite > 0) {  // holes of an organized cloud: closed up in order
    std::size_t kept = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (raw[i].allFinite()) raw[kept++] = raw[i];
    raw.resize(kept);
  }
  PointSet set;
  set.source = path;
  set.viewpoint = viewpoint;
  std::uint64_t height = 1;
  if (keys->count("HEIGHT") > 0 && !count((*keys)["HEIGHT"][0], height)) return std::nullopt;
  set.organized = height > 1;
  set.single_precision = row->axes[0].is_float && row->axes[1].is_float && row->axes[2].is_float;
  set.nan_dropped = non_finite;
  set.points = std::move(raw);  // one group: PointSet::group stays empty
  return set;
}

}  // namespace spacecurve::io::detail
