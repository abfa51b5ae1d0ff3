#include "pcl_header_check.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string_view>
#include <utility>
#include <vector>

#include "number_text.h"
#include "pcd_values.h"
#include "spacecurve/common/error.h"
#include "spacecurve/common/message_text.h"

namespace spacecurve::io::detail {
namespace {

constexpr std::uint64_t kMaxPoints = 1ull << 36;

std::vector<std::string> tokens(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string t; in >> t;) out.push_back(t);
  return out;
}

bool toCount(const std::string& text, std::uint64_t& value) {
  if (text.empty() || !std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return false;
  if (text.size() > 12) return false;
  value = std::stoull(text);
  return true;
}

// Reads the next header line; false at end of file. Strips a trailing '\r'.
bool nextLine(std::ifstream& in, std::string& line, std::size_t& number) {
  if (!std::getline(in, line)) return false;
  ++number;
  // A line of only "\r" is kept as is: to PCL's PCD header parser it is white space (and crashed it).
  if (line.size() > 1 && line.back() == '\r') line.pop_back();
  return true;
}

std::uint64_t remainingBytes(std::ifstream& in, const std::string& path) {
  const auto at = in.tellg();
  const auto size = std::filesystem::file_size(path);
  return at < 0 ? 0 : size - static_cast<std::uint64_t>(at);
}

std::uint64_t countDataLines(std::ifstream& in, std::uint64_t enough) {
  std::uint64_t lines = 0;
  std::string line;
  while (lines < enough && std::getline(in, line))
    if (line.find_first_not_of(" \t\r") != std::string::npos) ++lines;
  return lines;
}

// The tokens of `line` with their 1-based columns, separated as PCL separates them (blanks, tabs and
// carriage returns only: "1\v2" is one token to PCL, so it must be one here too, and no number).
std::vector<std::pair<std::string_view, std::size_t>> tokensWithColumns(std::string_view line) {
  const auto separator = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  std::vector<std::pair<std::string_view, std::size_t>> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && separator(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !separator(line[i])) ++i;
    if (i > start) out.emplace_back(line.substr(start, i - start), start + 1);
  }
  return out;
}

// PCL's ASCII PCD reader keeps a row with the wrong number of values as a point of zeros (a silent (0,0,0)
// target), reads '#' rows as numbers, and reads a value it cannot parse through atof (45,0 as 45, abc as 0,
// 0x1p3 as 8, 1e-50 as a float 0): every row must hold exactly one value per field and count, each of
// the text reader's grammar and within its type.
void checkAsciiRows(std::ifstream& in, const std::string& path, std::size_t number, std::uint64_t points,
                    const std::vector<PcdValueSpec>& fields) {
  std::uint64_t per_row = 0;
  for (const PcdValueSpec& field : fields) per_row += field.count;
  std::uint64_t rows = 0;
  std::string line;
  while (rows < points && nextLine(in, line, number)) {
    if (line.empty()) continue;  // PCL skips empty rows, but reads a row of white space as a point of zeros
    const auto t = tokensWithColumns(line);
    if (t.size() != per_row || t[0].first[0] == '#')
      throw InputError(path, number, 0,
                       "data row has " + std::to_string(t.size()) + " values" +
                           (!t.empty() && t[0].first[0] == '#' ? " (a comment)" : "") + "; expected " +
                           std::to_string(per_row) + " (one per field and count)");
    std::size_t k = 0;
    for (const PcdValueSpec& field : fields)
      for (std::uint64_t c = 0; c < field.count; ++c, ++k)
        if (const std::string problem = pcdValueProblem(t[k].first, field); !problem.empty())
          throw InputError(path, number, t[k].second, problem);
    ++rows;
  }
  if (rows < points)
    throw InputError(path, 0, 0,
                     "truncated: header says " + std::to_string(points) + " points, file has " +
                         std::to_string(rows) + " data lines; expected one line per point");
}

// PCL's header parser reads on past DATA, line by line: it skips empty lines and '#' comments and parses
// the first other line (trimmed) as header if it starts with a keyword. A binary body that reads as, say,
// "\nCOLUMNS ..." is then taken as a second field list and corrupts memory (fuzz_pcd_reader, twice: first
// with the keyword right after DATA, then after an empty line). `in` is at the body; it is left there.
void refuseKeywordAfterData(std::ifstream& in, const std::string& path, std::size_t data_line) {
  const std::streampos body = in.tellg();
  std::size_t number = data_line;
  std::string line;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    const auto first = line.find_first_not_of(" \t\r\n\v\f");
    if (first == std::string::npos) break;  // blank after trimming: PCL stops there
    if (line[first] == '#') continue;
    for (const char* keyword :
         {"COLUMNS", "FIELDS", "SIZE", "TYPE", "COUNT", "WIDTH", "HEIGHT", "VIEWPOINT", "POINTS", "DATA"})
      if (line.compare(first, std::strlen(keyword), keyword) == 0)
        throw InputError(path, number, 1,
                         std::string("binary data reads as the header keyword ") + keyword +
                             ", which PCL's reader would take as header; expected the binary body");
    break;
  }
  in.clear();
  in.seekg(body);
}

}  // namespace

namespace {

// The keyword lines of a PCD header, up to and including DATA; `number` is then DATA's line.
struct PcdHeader {
  std::map<std::string, std::vector<std::string>> keys;
  std::map<std::string, std::size_t> line_of;
  std::size_t number = 0;
};

PcdHeader readPcdHeader(std::ifstream& in, const std::string& path) {
  PcdHeader h;
  std::string line;
  static const std::vector<std::string> kKeywords{"VERSION", "FIELDS", "SIZE",      "TYPE",   "COUNT",
                                                  "WIDTH",   "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
  for (std::size_t keyword_lines = 0;
       h.keys.count("DATA") == 0;) {  // comments do not count against the limit
    if (!nextLine(in, line, h.number) || keyword_lines > 1000)
      throw InputError(path, h.number, 0,
                       "PCD header has no DATA line; expected a PCD header ending in DATA");
    if (line.empty() || line[0] == '#') continue;
    ++keyword_lines;
    // PCL's header parser crashes on a line of only white space and rejects one that starts with it.
    if (std::isspace(static_cast<unsigned char>(line[0])))
      throw InputError(path, h.number, 1,
                       "header line starts with white space; expected a PCD header keyword at its start");
    const auto t = tokens(line);
    if (t.empty()) continue;
    if (std::find(kKeywords.begin(), kKeywords.end(), t[0]) == kKeywords.end())
      throw InputError(path, h.number, 1,
                       echoed(t[0]) +
                           " is not a PCD header keyword; expected VERSION, FIELDS, SIZE, TYPE, COUNT, "
                           "WIDTH, HEIGHT, VIEWPOINT, POINTS or DATA");
    h.keys[t[0]] = std::vector<std::string>(t.begin() + 1, t.end());
    h.line_of[t[0]] = h.number;
  }
  return h;
}

// FIELDS, SIZE, TYPE and COUNT as one spec per value of a row; `point_step` the bytes of a binary row.
std::vector<PcdValueSpec> fieldLayout(PcdHeader& h, const std::string& path, std::uint64_t& point_step) {
  for (const char* required : {"FIELDS", "SIZE", "TYPE", "WIDTH"})
    if (h.keys.count(required) == 0)
      throw InputError(path, 0, 0,
                       std::string("PCD header has no ") + required +
                           " line; expected FIELDS, SIZE, TYPE and WIDTH lines");
  const std::size_t fields = h.keys["FIELDS"].size();
  if (h.keys.count("COUNT") == 0) h.keys["COUNT"] = std::vector<std::string>(fields, "1");
  for (const char* list : {"SIZE", "TYPE", "COUNT"})
    if (h.keys[list].size() != fields)
      throw InputError(path, h.line_of[list], 0,
                       std::string(list) + " has " + std::to_string(h.keys[list].size()) +
                           " entries; expected one per field (" + std::to_string(fields) + ")");
  std::vector<PcdValueSpec> values;
  std::uint64_t per_row = 0;
  point_step = 0;
  for (std::size_t f = 0; f < fields; ++f) {
    std::uint64_t size = 0, count = 0;
    const std::string& type = h.keys["TYPE"][f];
    if (!toCount(h.keys["SIZE"][f], size) || (size != 1 && size != 2 && size != 4 && size != 8))
      throw InputError(path, h.line_of["SIZE"], 0,
                       "SIZE " + echoed(h.keys["SIZE"][f]) + "; expected 1, 2, 4 or 8");
    if (type != "F" && type != "I" && type != "U")
      throw InputError(path, h.line_of["TYPE"], 0, "TYPE " + echoed(type) + "; expected F, I or U");
    if (type == "F" && size != 4 && size != 8)
      throw InputError(path, h.line_of["TYPE"], 0,
                       "TYPE F with SIZE " + std::to_string(size) + "; expected SIZE 4 or 8 for F");
    if (!toCount(h.keys["COUNT"][f], count) || count == 0 || count > 1u << 20)
      throw InputError(path, h.line_of["COUNT"], 0,
                       "COUNT " + echoed(h.keys["COUNT"][f]) + "; expected a positive count");
    point_step += size * count;  // at most 8 * 2^20 per field, fields fewer than the bytes of their line
    per_row += count;
    if (per_row > (std::uint64_t{1} << 24))
      throw InputError(path, h.line_of["COUNT"], 0,
                       "more than 2^24 values per point; expected fewer fields and counts");
    values.push_back(PcdValueSpec{h.keys["FIELDS"][f], type[0], static_cast<unsigned>(size), count});
  }
  // PCL keeps a row's size in 32 bits.
  if (point_step > 0xffffffffu)
    throw InputError(path, h.line_of["SIZE"], 0,
                     "a point of " + std::to_string(point_step) + " bytes; expected at most 4 GiB per point");
  return values;
}

std::uint64_t pointCount(PcdHeader& h, const std::string& path) {
  std::uint64_t width = 0, height = 1;
  if (h.keys["WIDTH"].size() != 1 || !toCount(h.keys["WIDTH"][0], width))
    throw InputError(path, h.line_of["WIDTH"], 0, "WIDTH is not a count; expected one whole number");
  if (h.keys.count("HEIGHT") && (h.keys["HEIGHT"].size() != 1 || !toCount(h.keys["HEIGHT"][0], height)))
    throw InputError(path, h.line_of["HEIGHT"], 0, "HEIGHT is not a count; expected one whole number");
  if (width > kMaxPoints || (height > 0 && width > kMaxPoints / height))
    throw InputError(path, h.line_of["WIDTH"], 0,
                     "WIDTH x HEIGHT is implausibly large; expected at most 2^36 points");
  const std::uint64_t points = width * height;
  if (h.keys.count("POINTS")) {
    std::uint64_t stated = 0;
    if (h.keys["POINTS"].size() != 1 || !toCount(h.keys["POINTS"][0], stated))
      throw InputError(path, h.line_of["POINTS"], 0, "POINTS is not a count; expected one whole number");
    if (stated != points)
      throw InputError(path, h.line_of["POINTS"], 0,
                       "POINTS " + std::to_string(stated) + " disagrees with WIDTH x HEIGHT = " +
                           std::to_string(points) + "; expected the two to agree");
  }
  if (points == 0)
    throw InputError(path, h.line_of["WIDTH"], 0, "PCD holds no points; expected at least one");
  return points;
}

// PCL sizes a cloud's data in 32 bits: more than 4 GiB is refused before PCL would allocate too little
// (a division, since the product of a crafted header wraps around 2^64).
void checkPclLimit(const std::string& path, std::uint64_t points, std::uint64_t point_step) {
  if (points > 0xffffffffu / point_step)
    throw InputError(
        path, 0, 0,
        "PCD data of " + std::to_string(points) + " points of " + std::to_string(point_step) +
            " bytes is more than PCL's reader holds (4 GiB); expected less, or float x, y, z fields only");
}

// Binary bodies: `points` rows of `step` bytes.
void checkBinaryBody(std::ifstream& in, const std::string& path, const std::string& data,
                     std::uint64_t points, std::uint64_t step) {
  const std::uint64_t have = remainingBytes(in, path);
  if (data == "binary" && points > have / step)  // a division: the product of a crafted header may wrap
    throw InputError(
        path, 0, 0,
        "truncated binary PCD: header says " + std::to_string(points) + " points (" +
            (points > ~std::uint64_t{0} / step ? std::to_string(points) + " x " + std::to_string(step)
                                               : std::to_string(points * step)) +
            " bytes), file has " + std::to_string(have) + "; expected the whole data block");
  checkPclLimit(path, points, step);
  if (data == "binary") return;
  const std::uint64_t expected = points * step;  // below 2^32 now
  std::uint32_t sizes[2] = {0, 0};
  if (have < 8 || !in.read(reinterpret_cast<char*>(sizes), 8))
    throw InputError(path, 0, 0,
                     "truncated compressed PCD: no size words after the header; expected compressed and "
                     "uncompressed sizes");
  if (sizes[1] != expected)
    throw InputError(path, 0, 0,
                     "compressed PCD unpacks to " + std::to_string(sizes[1]) + " bytes; header says " +
                         std::to_string(expected));
  if (have - 8 < sizes[0])
    throw InputError(path, 0, 0,
                     "truncated compressed PCD: " + std::to_string(sizes[0]) + " compressed bytes stated, " +
                         std::to_string(have - 8) + " present; expected the whole compressed block");
  // LZF writes at most 264 bytes from a 3-byte back reference: a block cannot unpack to more than ~88 times
  // its size.
  if (sizes[1] / 100 > sizes[0])
    throw InputError(path, 0, 0,
                     "compressed PCD of " + std::to_string(sizes[0]) + " bytes claims to unpack to " +
                         std::to_string(sizes[1]) + "; expected at most 100 times the compressed size (LZF)");
}

}  // namespace

void checkPcdHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  PcdHeader h = readPcdHeader(in, path);
  std::uint64_t point_step = 0;
  const std::vector<PcdValueSpec> values = fieldLayout(h, path, point_step);
  const std::uint64_t points = pointCount(h, path);
  const std::string data = h.keys["DATA"].empty() ? "" : h.keys["DATA"][0];
  if (data == "ascii") {
    checkAsciiRows(in, path, h.number, points, values);
    checkPclLimit(path, points, point_step);
  } else if (data == "binary" || data == "binary_compressed") {
    refuseKeywordAfterData(in, path, h.number);
    checkBinaryBody(in, path, data, points, point_step);
  } else {
    throw InputError(path, h.line_of["DATA"], 0,
                     "DATA " + echoed(data) + "; expected ascii, binary or binary_compressed");
  }
}

namespace {

// An element of a PLY header: its name, count and properties.
struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::uint64_t size = 0;  // bytes per element in binary (lists counted as empty: a lower bound)
  bool has_list = false;
  std::vector<std::string> properties;
  // Each property's bytes in binary: the scalar's, or a list's count and item sizes (0 where unknown).
  struct Layout {
    bool list = false;
    int size = 0, count_size = 0;
  };
  std::vector<Layout> layout;
};

// The format and elements of a PLY header.
struct PlyHeader {
  std::string format;
  std::vector<PlyElement> elements;
  std::size_t lines = 0;  // the header's, end_header included
};

// A property line (its tokens `t`, line `number`) added to the last element.
void addPlyProperty(std::vector<PlyElement>& elements, const std::vector<std::string>& t,
                    const std::string& path, std::size_t number) {
  static const std::map<std::string, int> kSizes{{"char", 1},  {"uchar", 1},   {"int8", 1},   {"uint8", 1},
                                                 {"short", 2}, {"ushort", 2},  {"int16", 2},  {"uint16", 2},
                                                 {"int", 4},   {"uint", 4},    {"int32", 4},  {"uint32", 4},
                                                 {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
  if (elements.empty())
    throw InputError(path, number, 1, "property before any element; expected an element line first");
  PlyElement& e = elements.back();
  if (t.size() >= 2 && t[1] == "list") {
    e.has_list = true;
    e.properties.push_back(t.size() >= 5 ? t[4] : "?");
    if (t.size() >= 3 && kSizes.count(t[2]))
      e.size += static_cast<std::uint64_t>(kSizes.at(t[2]));  // the item count
    // PCL's parser takes unsigned 8, 16 and 32 bit and signed 32 bit counts only.
    static const std::map<std::string, int> kCountSizes{{"uchar", 1},  {"uint8", 1}, {"ushort", 2},
                                                        {"uint16", 2}, {"uint", 4},  {"uint32", 4},
                                                        {"int", 4},    {"int32", 4}};
    e.layout.push_back({true, t.size() >= 4 && kSizes.count(t[3]) ? kSizes.at(t[3]) : 0,
                        t.size() >= 3 && kCountSizes.count(t[2]) ? kCountSizes.at(t[2]) : 0});
  } else if (t.size() == 3 && kSizes.count(t[1])) {
    e.size += static_cast<std::uint64_t>(kSizes.at(t[1]));
    e.properties.push_back(t[2]);
    e.layout.push_back({false, kSizes.at(t[1]), 0});
  } else {
    throw InputError(path, number, 1, "malformed property line; expected 'property TYPE NAME'");
  }
}

// The header from "ply" to end_header (`in` is then at the body), with a format line.
PlyHeader readPlyHeader(std::ifstream& in, const std::string& path) {
  std::string line;
  std::size_t number = 0;
  if (!nextLine(in, line, number) || line != "ply")
    throw InputError(path, 1, 1, "not a PLY file; expected 'ply' on the first line");
  PlyHeader h;
  for (std::size_t header_lines = 0;;) {  // comments do not count against the limit
    if (!nextLine(in, line, number) || header_lines > 10000)
      throw InputError(path, number, 0,
                       "PLY header has no end_header; expected a header ending in end_header");
    const auto t = tokens(line);
    if (t.empty() || t[0] == "comment" || t[0] == "obj_info") continue;
    ++header_lines;
    if (t[0] == "end_header") {
      h.lines = number;
      break;
    }
    if (t[0] == "format") {
      if (t.size() < 2 || (t[1] != "ascii" && t[1] != "binary_little_endian" && t[1] != "binary_big_endian"))
        throw InputError(path, number, 1,
                         "unknown PLY format; expected ascii, binary_little_endian or binary_big_endian");
      h.format = t[1];
    } else if (t[0] == "element") {
      PlyElement e;
      if (t.size() != 3 || !toCount(t[2], e.count) || e.count > kMaxPoints)
        throw InputError(path, number, 1, "malformed element line; expected 'element NAME COUNT'");
      e.name = t[1];
      h.elements.push_back(e);
    } else if (t[0] == "property") {
      addPlyProperty(h.elements, t, path, number);
    } else {
      throw InputError(
          path, number, 1,
          echoed(t[0]) +
              " is not a PLY header keyword; expected format, element, property, comment or end_header");
    }
  }
  if (h.format.empty())
    throw InputError(
        path, 0, 0,
        "PLY header has no format line; expected format ascii|binary_little_endian|binary_big_endian 1.0");
  return h;
}

// PCL allocates the vertices from the header: the body must hold them first. An ascii vertex line of P
// values takes at least 2P bytes (a digit and a blank or '\n' each).
void checkPlyBody(std::ifstream& in, const std::string& path, const PlyHeader& h,
                  std::vector<PlyElement>::const_iterator vertex) {
  const std::uint64_t have = remainingBytes(in, path);
  if (h.format == "ascii") {
    if (vertex->count > (have + 1) / (2 * vertex->properties.size()) ||
        countDataLines(in, vertex->count) < vertex->count)
      throw InputError(
          path, 0, 0, "truncated PLY: fewer vertex lines than the header says; expected one line per vertex");
    return;
  }
  std::uint64_t needed = 0;  // bytes up to the end of the vertices (at least, where an element has lists)
  bool lists = false;
  for (auto e = h.elements.begin(); e != h.elements.end(); ++e) {  // counts <= 2^36, sizes < 2^17: no wrap
    needed += e->count * e->size;
    lists = lists || e->has_list;
    if (e == vertex) break;
  }
  if (have < needed)
    throw InputError(path, 0, 0,
                     "truncated binary PLY: its vertices need " + std::string(lists ? "at least " : "") +
                         std::to_string(needed) +
                         " bytes, the file is shorter; expected the whole vertex block");
}

// PCL's PLYReader sizes every point by the first vertex's list counts and asserts (SIGABRT) when a later
// vertex holds more (ply_io.cpp, "Incorrect data index specified"; fuzz_ply_reader,
// regress_vertex_list_property). Its own writer stores a field of count 3 so, always 3: only a count that
// changes is refused. `in` is at the body.
std::string listChange(const std::string& name, std::uint64_t vertex, std::uint64_t count,
                       std::uint64_t first) {
  return "vertex " + std::to_string(vertex) + "'s list property '" + name + "' has " + std::to_string(count) +
         " items, the first vertex's " + std::to_string(first) +
         "; expected the same count in every vertex (PCL's reader sizes every point by the first)";
}

// A list's item count (false where the file ends first).
bool readCount(std::ifstream& in, int size, bool big_endian, std::uint64_t& value) {
  unsigned char bytes[8] = {};
  in.read(reinterpret_cast<char*>(bytes), size);
  if (in.gcount() != size) return false;
  value = 0;
  for (int b = 0; b < size; ++b)
    value |= static_cast<std::uint64_t>(bytes[big_endian ? size - 1 - b : b]) << (8 * b);
  return true;
}

bool skipBytes(std::ifstream& in, std::uint64_t n) {
  if (n > static_cast<std::uint64_t>(std::numeric_limits<std::streamsize>::max())) return false;
  in.ignore(static_cast<std::streamsize>(n));
  return static_cast<std::uint64_t>(in.gcount()) == n;
}

// PCL's reader allots the points at first as if every vertex list held one item; the first vertex's real
// size fixes the point only after it is read, so a first vertex whose lists need more than that allotment
// over all vertices writes past it (the assert again, fuzz_ply_reader on a one-vertex file).
void checkFirstVertexFits(const std::string& path, const PlyElement& vertex,
                          const std::vector<std::uint64_t>& first) {
  std::uint64_t allotted = 0, needed = 0;
  std::size_t list = 0;
  for (const PlyElement::Layout& p : vertex.layout) {
    const auto size = static_cast<std::uint64_t>(p.size);
    allotted += size;
    needed += p.list ? (list < first.size() ? first[list++] : 1) * size : size;
  }
  if (needed > allotted * vertex.count)
    throw InputError(path, 0, 0,
                     "the first vertex's lists hold " + std::to_string(needed) +
                         " bytes, more than PCL's reader " + "allots for all " +
                         std::to_string(vertex.count) + " vertices (" +
                         std::to_string(allotted * vertex.count) + "); expected lists that fit");
}

// A binary body that ends inside an element (its lists' counts ask for more than the file holds).
InputError truncated(const std::string& path, const std::string& element, std::uint64_t r) {
  return InputError(path, 0, 0,
                    "truncated binary PLY: the file ends inside " + element + " " + std::to_string(r) +
                        " (its lists hold more than the file); expected the whole element");
}

// The binary body up to the vertices' end: a vertex list count that changes, or a body that ends inside it,
// is refused; a count type PCL's parser does not take is left to PCL to report.
void checkBinaryVertexLists(std::ifstream& in, const std::string& path, const PlyHeader& h,
                            std::vector<PlyElement>::const_iterator vertex) {
  const bool big = h.format == "binary_big_endian";
  for (auto e = h.elements.begin(); e != h.elements.end(); ++e) {
    if (e->layout.empty()) continue;
    std::vector<std::uint64_t> first;
    for (std::uint64_t r = 0; r < e->count; ++r) {
      std::size_t list = 0;
      for (std::size_t q = 0; q < e->layout.size(); ++q) {
        const PlyElement::Layout& p = e->layout[q];
        std::uint64_t count = 0;
        if (!p.list) {
          if (!skipBytes(in, static_cast<std::uint64_t>(p.size))) throw truncated(path, e->name, r);
          continue;
        }
        if (p.count_size == 0 || p.size == 0) return;
        if (!readCount(in, p.count_size, big, count)) throw truncated(path, e->name, r);
        if (e == vertex && r == 0) first.push_back(count);
        if (e == vertex && r > 0 && list < first.size() && count != first[list])
          throw InputError(path, 0, 0, listChange(e->properties[q], r, count, first[list]));
        ++list;
        if (count > (1ull << 32) || !skipBytes(in, count * static_cast<std::uint64_t>(p.size)))
          throw truncated(path, e->name, r);
      }
    }
    if (e == vertex) {
      checkFirstVertexFits(path, *e, first);
      return;
    }
  }
}

void checkAsciiVertexLists(std::ifstream& in, const std::string& path, const PlyHeader& h,
                           std::vector<PlyElement>::const_iterator vertex) {
  std::size_t number = h.lines;
  std::string line;
  for (auto e = h.elements.begin(); e != vertex; ++e)  // one line an element, as PCL's parser reads them
    for (std::uint64_t r = 0; r < e->count; ++r)
      if (!nextLine(in, line, number)) return;
  std::vector<std::uint64_t> first;
  for (std::uint64_t r = 0; r < vertex->count && nextLine(in, line, number); ++r) {
    const auto t = tokens(line);
    std::size_t at = 0, list = 0;
    for (std::size_t q = 0; q < vertex->layout.size() && at < t.size(); ++q) {
      if (!vertex->layout[q].list) {
        ++at;
        continue;
      }
      std::uint64_t count = 0;
      if (!toCount(t[at], count)) return;  // PCL's parser reports it
      if (r == 0)
        first.push_back(count);
      else if (list >= first.size())
        return;  // a short first line: PCL's parser reports it
      else if (count != first[list])
        throw InputError(path, number, 0, listChange(vertex->properties[q], r, count, first[list]));
      ++list;
      at += 1 + count;
    }
    if (r == 0) checkFirstVertexFits(path, *vertex, first);
  }
}

void checkVertexLists(std::ifstream& in, const std::string& path, const PlyHeader& h,
                      std::vector<PlyElement>::const_iterator vertex) {
  if (h.format == "ascii")
    checkAsciiVertexLists(in, path, h, vertex);
  else
    checkBinaryVertexLists(in, path, h, vertex);
}

}  // namespace

void checkPlyHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const PlyHeader h = readPlyHeader(in, path);
  const auto vertex = std::find_if(h.elements.begin(), h.elements.end(),
                                   [](const PlyElement& e) { return e.name == "vertex"; });
  if (vertex == h.elements.end() || vertex->count == 0)
    throw InputError(path, 0, 0,
                     "PLY has no vertices (faces only?); expected an 'element vertex N' with N > 0");
  for (const char* axis : {"x", "y", "z"})
    if (std::find(vertex->properties.begin(), vertex->properties.end(), axis) == vertex->properties.end())
      throw InputError(
          path, 0, 0,
          std::string("PLY vertices have no property '") + axis + "'; expected x, y and z vertex properties");
  checkPlyBody(in, path, h, vertex);
  if (vertex->has_list) {
    in.clear();
    in.seekg(0);
    std::string line;
    for (std::size_t q = 0; q < h.lines; ++q) std::getline(in, line);
    checkVertexLists(in, path, h, vertex);
  }
}

}  // namespace spacecurve::io::detail
