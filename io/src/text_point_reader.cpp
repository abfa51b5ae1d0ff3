// Text point reader: csv / txt / tsv / xyz with an optional header row.
#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "spacecurve/common/error.h"
#include "spacecurve/common/parallel.h"
#include "spacecurve/io/point_reader.h"

namespace spacecurve::io {
namespace {

struct Field {
  std::string_view text;
  std::size_t column;  // 1-based character column in the line
};

enum class Delimiter { kComma, kSemicolon, kWhitespace };

const char* delimiterName(Delimiter d) {
  switch (d) {
    case Delimiter::kComma: return "','";
    case Delimiter::kSemicolon: return "';'";
    default: return "white space";
  }
}

bool isBlank(char c) { return c == ' ' || c == '\t'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && isBlank(s.front())) s.remove_prefix(1);
  while (!s.empty() && isBlank(s.back())) s.remove_suffix(1);
  return s;
}

std::vector<Field> split(std::string_view line, Delimiter delimiter) {
  std::vector<Field> fields;
  if (delimiter == Delimiter::kWhitespace) {
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && isBlank(line[i])) ++i;
      if (i == line.size()) break;
      const std::size_t start = i;
      while (i < line.size() && !isBlank(line[i])) ++i;
      fields.push_back({line.substr(start, i - start), start + 1});
    }
    return fields;
  }
  const char sep = delimiter == Delimiter::kComma ? ',' : ';';
  std::size_t start = 0;
  while (true) {
    const std::size_t end = std::min(line.find(sep, start), line.size());
    std::string_view raw = line.substr(start, end - start);
    std::size_t lead = 0;
    while (lead < raw.size() && isBlank(raw[lead])) ++lead;
    fields.push_back({trim(raw), start + lead + 1});
    if (end == line.size()) break;
    start = end + 1;
  }
  return fields;
}

// Parses a whole field as a double; false if it is not a number at all.
bool parseNumber(std::string_view text, double& value) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return false;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size();
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (out.size() >= 2 && (out.front() == '"' || out.front() == '\'') && out.back() == out.front())
    out = out.substr(1, out.size() - 2);
  return out;
}

// One line of the file, with its 1-based number.
struct Line {
  std::string_view text;
  std::size_t number;
};

std::vector<Line> contentLines(std::string_view text) {
  std::vector<Line> lines;
  std::size_t number = 0, pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    ++number;
    pos = end + 1;
    const std::string_view content = trim(line);
    if (content.empty() || content.front() == '#') continue;
    lines.push_back({line, number});
  }
  return lines;
}

Delimiter detectDelimiter(std::string_view line) {
  // Semicolons first: a file that uses them may write decimal commas (1,5;2,0;3,25), which is then a clear
  // "not a number" error rather than a column count.
  if (line.find(';') != std::string_view::npos) return Delimiter::kSemicolon;
  if (line.find(',') != std::string_view::npos) return Delimiter::kComma;
  return Delimiter::kWhitespace;
}

using Selection = std::vector<std::array<std::size_t, 3>>;  // per group: column of x, y, z

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ",") + n;
  return out;
}

Selection selectFromOptions(const std::vector<std::string>& columns, const std::vector<std::string>& header,
                            std::size_t field_count, const std::string& name) {
  if (columns.size() != 3)
    throw ConfigError("--columns: got " + std::to_string(columns.size()) + " fields; expected exactly three (x,y,z)");
  std::array<std::size_t, 3> picked{};
  for (std::size_t axis = 0; axis < 3; ++axis) {
    std::size_t index = 0;
    const std::string& c = columns[axis];
    const auto [end, ec] = std::from_chars(c.data(), c.data() + c.size(), index);
    if (ec == std::errc() && end == c.data() + c.size()) {
      picked[axis] = index;
    } else {
      const auto it = std::find(header.begin(), header.end(), lower(c));
      if (it == header.end())
        throw InputError(name, 0, 0,
                         "--columns: no field named '" + c + "'; expected one of the header's fields (" +
                             (header.empty() ? std::string("the file has no header") : joined(header)) + ")");
      picked[axis] = static_cast<std::size_t>(it - header.begin());
    }
    if (picked[axis] >= field_count)
      throw InputError(name, 0, 0,
                       "--columns asks for column " + std::to_string(picked[axis]) + " but rows have " +
                           std::to_string(field_count) + " fields; expected 0-based columns below " + std::to_string(field_count));
  }
  return {picked};
}

// x,y,z by header name; a header that repeats x y z gives one group per repetition.
Selection selectFromHeader(const std::vector<std::string>& header, const std::string& name,
                           std::size_t line) {
  std::array<std::vector<std::size_t>, 3> positions;
  const std::array<const char*, 3> axes{"x", "y", "z"};
  for (std::size_t i = 0; i < header.size(); ++i)
    for (std::size_t axis = 0; axis < 3; ++axis)
      if (header[i] == axes[axis]) positions[axis].push_back(i);
  const std::size_t groups = positions[0].size();
  if (groups == 0 || positions[1].size() != groups || positions[2].size() != groups)
    throw InputError(name, line, 1,
                     "header '" + joined(header) +
                         "' has no complete x,y,z field set; expected fields named x, y and z (or --columns)");
  Selection selection(groups);
  for (std::size_t g = 0; g < groups; ++g)
    for (std::size_t axis = 0; axis < 3; ++axis) selection[g][axis] = positions[axis][g];
  return selection;
}

void checkText(std::string_view text, const std::string& name) {
  if (std::all_of(text.begin(), text.end(), [](char c) { return std::isspace(static_cast<unsigned char>(c)); }))
    throw InputError(name, 0, 0, "file is empty; expected rows of x,y,z numbers");
  std::size_t line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n') ++line;
    if (c == 0 || (c < 0x20 && c != '\n' && c != '\r' && c != '\t'))
      throw InputError(name, line, 0, "binary data in a text file; expected rows of x,y,z numbers");
  }
}

// Columns of the optional attributes (normals, intensity, colour) named by the header; -1 where absent.
struct AttributeColumns {
  std::array<long, 3> normal{-1, -1, -1};
  long intensity = -1;
  std::array<long, 3> rgb{-1, -1, -1};
};

long columnOf(const std::vector<std::string>& header, std::initializer_list<const char*> names) {
  for (const char* n : names) {
    const auto it = std::find(header.begin(), header.end(), n);
    if (it != header.end()) return static_cast<long>(it - header.begin());
  }
  return -1;
}

AttributeColumns attributeColumns(const std::vector<std::string>& header) {
  AttributeColumns c;
  c.normal = {columnOf(header, {"nx", "normal_x"}), columnOf(header, {"ny", "normal_y"}),
              columnOf(header, {"nz", "normal_z"})};
  if (std::find(c.normal.begin(), c.normal.end(), -1) != c.normal.end()) c.normal = {-1, -1, -1};
  c.intensity = columnOf(header, {"intensity", "i"});
  c.rgb = {columnOf(header, {"r", "red"}), columnOf(header, {"g", "green"}), columnOf(header, {"b", "blue"})};
  if (std::find(c.rgb.begin(), c.rgb.end(), -1) != c.rgb.end()) c.rgb = {-1, -1, -1};
  return c;
}

double attributeValue(const std::vector<Field>& fields, long column, const std::string& name, std::size_t line,
                      const char* what) {
  const Field& f = fields[static_cast<std::size_t>(column)];
  double v = 0;
  if (!parseNumber(f.text, v) || !std::isfinite(v))
    throw InputError(name, line, f.column, "'" + std::string(f.text) + "' is not a number; expected a finite " + what);
  return v;
}

void readAttributes(const std::vector<Field>& fields, const AttributeColumns& c, const std::string& name,
                    std::size_t line, PointSet& set) {
  if (c.normal[0] >= 0) {
    Eigen::Vector3d n;
    for (int k = 0; k < 3; ++k) n[k] = attributeValue(fields, c.normal[static_cast<std::size_t>(k)], name, line, "normal");
    set.normals.push_back(n);
  }
  if (c.intensity >= 0)
    set.intensity.push_back(static_cast<float>(attributeValue(fields, c.intensity, name, line, "intensity")));
  if (c.rgb[0] >= 0) {
    std::array<std::uint8_t, 3> rgb{};
    for (std::size_t k = 0; k < 3; ++k) {
      const double v = attributeValue(fields, c.rgb[k], name, line, "colour");
      if (v < 0 || v > 255 || v != std::floor(v))
        throw InputError(name, line, fields[static_cast<std::size_t>(c.rgb[k])].column,
                         "colour '" + std::string(fields[static_cast<std::size_t>(c.rgb[k])].text) +
                             "' is out of range; expected an integer 0-255");
      rgb[k] = static_cast<std::uint8_t>(v);
    }
    set.rgb.push_back(rgb);
  }
}

// The fast path of one data row: the selected fields parsed in place (no allocation) into `out` (three
// per group). False when anything is off (field count, a selected field that is not a finite number):
// the caller then takes the general path, which reports the error exactly.
bool fastRow(std::string_view line, Delimiter delimiter, std::size_t field_count, const std::vector<int>& target,
             double* out) {
  const char* p = line.data();
  const char* const end = p + line.size();
  const char sep = delimiter == Delimiter::kComma ? ',' : ';';
  std::size_t field = 0;
  while (true) {
    const char* a = p;
    const char* b = p;
    if (delimiter == Delimiter::kWhitespace) {
      while (a < end && isBlank(*a)) ++a;
      if (a == end) break;
      b = a;
      while (b < end && !isBlank(*b)) ++b;
      p = b;
    } else {
      while (b < end && *b != sep) ++b;
      p = b;
      while (a < b && isBlank(*a)) ++a;
      while (b > a && isBlank(b[-1])) --b;
    }
    if (field >= field_count) return false;
    const int t = target[field++];
    if (t >= 0) {
      if (a < b && *a == '+') ++a;
      if (a == b) return false;
      const auto [stop, ec] = std::from_chars(a, b, out[t]);
      if (ec != std::errc() || stop != b || !std::isfinite(out[t])) return false;
    }
    if (delimiter != Delimiter::kWhitespace) {
      if (p == end) break;
      ++p;  // past the separator
    }
  }
  return field == field_count;
}

}  // namespace

PointSet parseTextPoints(std::string_view text, const std::string& name, const ReadOptions& options) {
  if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // UTF-8 BOM
  checkText(text, name);
  const std::vector<Line> lines = contentLines(text);
  if (lines.empty()) throw InputError(name, 0, 0, "file holds only comments; expected rows of x,y,z numbers");

  const Delimiter delimiter = detectDelimiter(lines.front().text);
  const std::vector<Field> first = split(lines.front().text, delimiter);
  double unused = 0;
  const bool has_header =
      std::any_of(first.begin(), first.end(), [&](const Field& f) { return !parseNumber(f.text, unused); }) &&
      std::none_of(first.begin(), first.end(), [&](const Field& f) { return parseNumber(f.text, unused); });
  for (const Field& f : first) {  // "1,5;2,0" is European decimal commas, not a header
    std::string dotted(f.text);
    std::replace(dotted.begin(), dotted.end(), ',', '.');
    if (has_header && delimiter != Delimiter::kComma && dotted != f.text && parseNumber(dotted, unused))
      throw InputError(name, lines.front().number, f.column,
                       "'" + std::string(f.text) + "' has a decimal comma; expected a decimal point (" + dotted + ")");
  }
  std::vector<std::string> header;
  if (has_header)
    for (const Field& f : first) header.push_back(lower(f.text));
  const std::size_t field_count = first.size();

  Selection selection;
  if (!options.columns.empty()) {
    selection = selectFromOptions(options.columns, header, field_count, name);
  } else if (has_header) {
    selection = selectFromHeader(header, name, lines.front().number);
  } else if (field_count == 3) {
    selection = {{0, 1, 2}};
  } else {
    throw InputError(name, lines.front().number, 1,
                     "found " + std::to_string(field_count) +
                         " columns and no header; expected 3 (x y z), a header naming x,y,z, or --columns");
  }

  PointSet set;
  set.source = name;
  set.group_count = selection.size();
  // Attributes only for a single group named by its header (a two-group file has no one set of them).
  AttributeColumns attributes;
  if (options.attributes && has_header && selection.size() == 1) attributes = attributeColumns(header);
  const bool with_attributes = attributes.normal[0] >= 0 || attributes.intensity >= 0 || attributes.rgb[0] >= 0;
  // Every row parsed into its slot, rows in parallel; a row the fast path does not take goes through the
  // general path, which throws the error of the earliest bad row (parallelFor rethrows the smallest).
  const std::size_t first_row = has_header ? 1 : 0, rows = lines.size() - first_row;
  std::vector<Points3> groups(selection.size(), Points3(rows));
  std::vector<int> target(field_count, -1);  // field -> 3 * group + axis, or -1
  bool fast = true;
  for (std::size_t g = 0; g < selection.size(); ++g)
    for (std::size_t axis = 0; axis < 3; ++axis) {
      int& t = target[selection[g][axis]];
      if (t >= 0) fast = false;  // one field used twice (--columns 0,0,1): general path only
      t = static_cast<int>(3 * g + axis);
    }
  const auto generalRow = [&](std::size_t row) {
    const Line& line = lines[first_row + row];
    const std::vector<Field> fields = split(line.text, delimiter);
    if (fields.size() != field_count)
      throw InputError(name, line.number, 1,
                       "found " + std::to_string(fields.size()) + " fields; expected " +
                           std::to_string(field_count) + " separated by " + delimiterName(delimiter));
    for (std::size_t g = 0; g < selection.size(); ++g) {
      Eigen::Vector3d p;
      for (std::size_t axis = 0; axis < 3; ++axis) {
        const Field& f = fields[selection[g][axis]];
        const std::string axis_name(1, "xyz"[axis]);
        if (!parseNumber(f.text, p[static_cast<int>(axis)]))
          throw InputError(name, line.number, f.column,
                           "'" + std::string(f.text) + "' is not a number; expected a decimal " + axis_name);
        if (!std::isfinite(p[static_cast<int>(axis)]))
          throw InputError(name, line.number, f.column,
                           "'" + std::string(f.text) + "' is not finite; expected a finite " + axis_name);
      }
      groups[g][row] = p;
    }
  };
  options.progress("reading points", 0, rows);
  if (with_attributes) {  // `convert` with normals, intensity or colour: the general path, row by row
    for (std::size_t row = 0; row < rows; ++row) {
      generalRow(row);
      const Line& line = lines[first_row + row];
      readAttributes(split(line.text, delimiter), attributes, name, line.number, set);
    }
  } else {
    parallelFor(rows, 0, [&](std::size_t row) {
      double values[3 * 16];
      if (fast && selection.size() <= 16 && fastRow(lines[first_row + row].text, delimiter, field_count, target, values)) {
        for (std::size_t g = 0; g < selection.size(); ++g)
          groups[g][row] = Eigen::Vector3d(values[3 * g], values[3 * g + 1], values[3 * g + 2]);
      } else {
        generalRow(row);
      }
    });
  }
  options.progress("reading points", rows, rows);
  if (groups.front().empty())
    throw InputError(name, 0, 0, "header only, no data rows; expected rows of x,y,z numbers");
  if (groups.size() == 1) {
    set.points = std::move(groups.front());
    set.group.assign(set.points.size(), 0);
  } else {
    for (std::size_t g = 0; g < groups.size(); ++g) {
      set.points.insert(set.points.end(), groups[g].begin(), groups[g].end());
      set.group.insert(set.group.end(), groups[g].size(), g);
    }
  }
  return set;
}

}  // namespace spacecurve::io
