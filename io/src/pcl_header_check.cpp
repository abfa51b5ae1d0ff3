#include "pcl_header_check.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "spacecurve/common/error.h"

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
  if (text.empty() || !std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; })) return false;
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

// PCL's ASCII PCD reader keeps a row with the wrong number of values as a point of zeros (a silent (0,0,0)
// target), and reads '#' rows as numbers: every row must hold exactly `values` numbers-to-be.
void checkAsciiRows(std::ifstream& in, const std::string& path, std::size_t number, std::uint64_t points,
                    std::uint64_t values) {
  std::uint64_t rows = 0;
  std::string line;
  while (rows < points && nextLine(in, line, number)) {
    if (line.empty()) continue;  // PCL skips empty rows, but reads a row of white space as a point of zeros
    const auto t = tokens(line);
    if (t.size() != values || t[0][0] == '#')
      throw InputError(path, number, 0,
                       "data row has " + std::to_string(t.size()) + " values" + (!t.empty() && t[0][0] == '#' ? " (a comment)" : "") +
                           "; expected " + std::to_string(values) + " (one per field and count)");
    ++rows;
  }
  if (rows < points)
    throw InputError(path, 0, 0, "truncated: header says " + std::to_string(points) + " points, file has " +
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
    for (const char* keyword : {"COLUMNS", "FIELDS", "SIZE", "TYPE", "COUNT", "WIDTH", "HEIGHT", "VIEWPOINT", "POINTS", "DATA"})
      if (line.compare(first, std::strlen(keyword), keyword) == 0)
        throw InputError(path, number, 1, std::string("binary data reads as the header keyword ") + keyword +
                                              ", which PCL's reader would take as header; expected the binary body");
    break;
  }
  in.clear();
  in.seekg(body);
}

}  // namespace

void checkPcdHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::map<std::string, std::vector<std::string>> keys;
  std::map<std::string, std::size_t> line_of;
  std::string line;
  std::size_t number = 0;
  static const std::vector<std::string> kKeywords{"VERSION", "FIELDS", "SIZE",   "TYPE", "COUNT",
                                                  "WIDTH",   "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
  while (keys.count("DATA") == 0) {
    if (!nextLine(in, line, number) || number > 1000)
      throw InputError(path, number, 0, "PCD header has no DATA line; expected a PCD header ending in DATA");
    if (line.empty() || line[0] == '#') continue;
    // PCL's header parser crashes on a line of only white space and rejects one that starts with it.
    if (std::isspace(static_cast<unsigned char>(line[0])))
      throw InputError(path, number, 1, "header line starts with white space; expected a PCD header keyword at its start");
    const auto t = tokens(line);
    if (t.empty()) continue;
    if (std::find(kKeywords.begin(), kKeywords.end(), t[0]) == kKeywords.end())
      throw InputError(path, number, 1, "'" + t[0].substr(0, 40) + "' is not a PCD header keyword; expected VERSION, FIELDS, SIZE, TYPE, COUNT, WIDTH, HEIGHT, VIEWPOINT, POINTS or DATA");
    keys[t[0]] = std::vector<std::string>(t.begin() + 1, t.end());
    line_of[t[0]] = number;
  }
  for (const char* required : {"FIELDS", "SIZE", "TYPE", "WIDTH"})
    if (keys.count(required) == 0) throw InputError(path, 0, 0, std::string("PCD header has no ") + required + " line; expected FIELDS, SIZE, TYPE and WIDTH lines");
  const std::size_t fields = keys["FIELDS"].size();
  if (keys.count("COUNT") == 0) keys["COUNT"] = std::vector<std::string>(fields, "1");
  for (const char* list : {"SIZE", "TYPE", "COUNT"})
    if (keys[list].size() != fields)
      throw InputError(path, line_of[list], 0, std::string(list) + " has " + std::to_string(keys[list].size()) +
                                                 " entries; expected one per field (" + std::to_string(fields) + ")");
  std::uint64_t point_step = 0, values = 0;
  for (std::size_t f = 0; f < fields; ++f) {
    std::uint64_t size = 0, count = 0;
    if (!toCount(keys["SIZE"][f], size) || (size != 1 && size != 2 && size != 4 && size != 8))
      throw InputError(path, line_of["SIZE"], 0, "SIZE '" + keys["SIZE"][f] + "'; expected 1, 2, 4 or 8");
    if (keys["TYPE"][f] != "F" && keys["TYPE"][f] != "I" && keys["TYPE"][f] != "U")
      throw InputError(path, line_of["TYPE"], 0, "TYPE '" + keys["TYPE"][f] + "'; expected F, I or U");
    if (!toCount(keys["COUNT"][f], count) || count == 0 || count > 1u << 20)
      throw InputError(path, line_of["COUNT"], 0, "COUNT '" + keys["COUNT"][f] + "'; expected a positive count");
    point_step += size * count;
    values += count;
  }
  std::uint64_t width = 0, height = 1, points = 0;
  if (keys["WIDTH"].size() != 1 || !toCount(keys["WIDTH"][0], width))
    throw InputError(path, line_of["WIDTH"], 0, "WIDTH is not a count; expected one whole number");
  if (keys.count("HEIGHT") && (keys["HEIGHT"].size() != 1 || !toCount(keys["HEIGHT"][0], height)))
    throw InputError(path, line_of["HEIGHT"], 0, "HEIGHT is not a count; expected one whole number");
  if (width > kMaxPoints || (height > 0 && width > kMaxPoints / height))
    throw InputError(path, line_of["WIDTH"], 0, "WIDTH x HEIGHT is implausibly large; expected at most 2^36 points");
  points = width * height;
  if (keys.count("POINTS")) {
    std::uint64_t stated = 0;
    if (keys["POINTS"].size() != 1 || !toCount(keys["POINTS"][0], stated))
      throw InputError(path, line_of["POINTS"], 0, "POINTS is not a count; expected one whole number");
    if (stated != points)
      throw InputError(path, line_of["POINTS"], 0, "POINTS " + std::to_string(stated) + " disagrees with WIDTH x HEIGHT = " + std::to_string(points) + "; expected the two to agree");
  }
  if (points == 0) throw InputError(path, line_of["WIDTH"], 0, "PCD holds no points; expected at least one");
  const std::string data = keys["DATA"].empty() ? "" : keys["DATA"][0];
  const std::uint64_t expected = points * point_step;
  if (data == "ascii") {
    checkAsciiRows(in, path, number, points, values);
  } else if (data == "binary") {
    refuseKeywordAfterData(in, path, number);
    const std::uint64_t have = remainingBytes(in, path);
    if (have < expected)
      throw InputError(path, 0, 0, "truncated binary PCD: header says " + std::to_string(points) + " points (" + std::to_string(expected) + " bytes), file has " + std::to_string(have) + "; expected the whole data block");
  } else if (data == "binary_compressed") {
    refuseKeywordAfterData(in, path, number);
    std::uint32_t sizes[2] = {0, 0};
    const std::uint64_t have = remainingBytes(in, path);
    if (have < 8 || !in.read(reinterpret_cast<char*>(sizes), 8))
      throw InputError(path, 0, 0, "truncated compressed PCD: no size words after the header; expected compressed and uncompressed sizes");
    if (sizes[1] != expected)
      throw InputError(path, 0, 0, "compressed PCD unpacks to " + std::to_string(sizes[1]) + " bytes; header says " + std::to_string(expected));
    if (have - 8 < sizes[0])
      throw InputError(path, 0, 0, "truncated compressed PCD: " + std::to_string(sizes[0]) + " compressed bytes stated, " + std::to_string(have - 8) + " present; expected the whole compressed block");
  } else {
    throw InputError(path, line_of["DATA"], 0, "DATA '" + data + "'; expected ascii, binary or binary_compressed");
  }
}

void checkPlyHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  std::size_t number = 0;
  if (!nextLine(in, line, number) || line != "ply") throw InputError(path, 1, 1, "not a PLY file; expected 'ply' on the first line");
  std::string format;
  struct Element {
    std::string name;
    std::uint64_t count = 0;
    std::uint64_t size = 0;  // bytes per element in binary, 0 if it has list properties
    bool has_list = false;
    std::vector<std::string> properties;
  };
  std::vector<Element> elements;
  static const std::map<std::string, int> kSizes{{"char", 1},  {"uchar", 1},  {"int8", 1},    {"uint8", 1},
                                                 {"short", 2}, {"ushort", 2}, {"int16", 2},   {"uint16", 2},
                                                 {"int", 4},   {"uint", 4},   {"int32", 4},   {"uint32", 4},
                                                 {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
  while (true) {
    if (!nextLine(in, line, number) || number > 10000) throw InputError(path, number, 0, "PLY header has no end_header; expected a header ending in end_header");
    const auto t = tokens(line);
    if (t.empty() || t[0] == "comment" || t[0] == "obj_info") continue;
    if (t[0] == "end_header") break;
    if (t[0] == "format") {
      if (t.size() < 2 || (t[1] != "ascii" && t[1] != "binary_little_endian" && t[1] != "binary_big_endian"))
        throw InputError(path, number, 1, "unknown PLY format; expected ascii, binary_little_endian or binary_big_endian");
      format = t[1];
    } else if (t[0] == "element") {
      Element e;
      if (t.size() != 3 || !toCount(t[2], e.count) || e.count > kMaxPoints)
        throw InputError(path, number, 1, "malformed element line; expected 'element NAME COUNT'");
      e.name = t[1];
      elements.push_back(e);
    } else if (t[0] == "property") {
      if (elements.empty()) throw InputError(path, number, 1, "property before any element; expected an element line first");
      Element& e = elements.back();
      if (t.size() >= 2 && t[1] == "list") {
        e.has_list = true;
        if (t.size() >= 5) e.properties.push_back(t[4]);
      } else if (t.size() == 3 && kSizes.count(t[1])) {
        e.size += static_cast<std::uint64_t>(kSizes.at(t[1]));
        e.properties.push_back(t[2]);
      } else {
        throw InputError(path, number, 1, "malformed property line; expected 'property TYPE NAME'");
      }
    } else {
      throw InputError(path, number, 1, "'" + t[0].substr(0, 40) + "' is not a PLY header keyword; expected format, element, property, comment or end_header");
    }
  }
  if (format.empty()) throw InputError(path, 0, 0, "PLY header has no format line; expected format ascii|binary_little_endian|binary_big_endian 1.0");
  const auto vertex = std::find_if(elements.begin(), elements.end(), [](const Element& e) { return e.name == "vertex"; });
  if (vertex == elements.end() || vertex->count == 0)
    throw InputError(path, 0, 0, "PLY has no vertices (faces only?); expected an 'element vertex N' with N > 0");
  for (const char* axis : {"x", "y", "z"})
    if (std::find(vertex->properties.begin(), vertex->properties.end(), axis) == vertex->properties.end())
      throw InputError(path, 0, 0, std::string("PLY vertices have no property '") + axis + "'; expected x, y and z vertex properties");
  if (format == "ascii") {
    if (countDataLines(in, vertex->count) < vertex->count) throw InputError(path, 0, 0, "truncated PLY: fewer vertex lines than the header says; expected one line per vertex");
    return;
  }
  std::uint64_t needed = 0;  // bytes up to the end of the vertices, where every element before is fixed-size
  for (auto e = elements.begin(); e != elements.end(); ++e) {
    if (e->has_list) return;  // sizes vary; leave it to PCL
    needed += e->count * e->size;
    if (e == vertex) break;
  }
  if (remainingBytes(in, path) < needed)
    throw InputError(path, 0, 0, "truncated binary PLY: its vertices need " + std::to_string(needed) + " bytes, the file is shorter; expected the whole vertex block");
}

}  // namespace spacecurve::io::detail
