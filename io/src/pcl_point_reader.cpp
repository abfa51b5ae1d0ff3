// PCD and PLY through PCL's readers, into PCL-free PointSet. Needs libpcl_io: built into the library and
// into the command line's module spacecurve_pcl_io.so (pcl_io.h).
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstring>
#include <optional>
#include <string>

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include "pcl_io.h"
#include "spacecurve/common/error.h"
#include "spacecurve/common/message_text.h"
#include "spacecurve/io/point_reader.h"

namespace spacecurve::io::detail {
namespace {

// Byte offset and type of one coordinate field of a PCLPointCloud2.
struct FieldView {
  std::size_t offset;
  std::uint8_t datatype;
};

FieldView findField(const pcl::PCLPointCloud2& blob, const std::string& name, const std::string& path) {
  for (const auto& f : blob.fields) {
    if (f.name != name) continue;
    if (f.datatype != pcl::PCLPointField::FLOAT32 && f.datatype != pcl::PCLPointField::FLOAT64)
      throw InputError(path, 0, 0,
                       "field " + echoed(name) + " is not float or double; expected floating x,y,z");
    return {f.offset, f.datatype};
  }
  throw InputError(path, 0, 0, "has no field " + echoed(name) + "; expected fields x, y and z");
}

double readValue(const std::uint8_t* at, std::uint8_t datatype) {
  if (datatype == pcl::PCLPointField::FLOAT32) {
    float v;
    std::memcpy(&v, at, sizeof v);
    return v;
  }
  double v;
  std::memcpy(&v, at, sizeof v);
  return v;
}

// An optional float or double field (normals, intensity); nullopt when absent or of another type.
std::optional<FieldView> optionalField(const pcl::PCLPointCloud2& blob, const std::string& name) {
  for (const auto& f : blob.fields)
    if (f.name == name && f.count == 1 &&
        (f.datatype == pcl::PCLPointField::FLOAT32 || f.datatype == pcl::PCLPointField::FLOAT64))
      return FieldView{f.offset, f.datatype};
  return std::nullopt;
}

// PCL's packed colour: a 4-byte `rgb` or `rgba` field (float or uint32), bytes b, g, r, a.
std::optional<std::size_t> colourField(const pcl::PCLPointCloud2& blob) {
  for (const auto& f : blob.fields)
    if ((f.name == "rgb" || f.name == "rgba") && f.count == 1 &&
        (f.datatype == pcl::PCLPointField::FLOAT32 || f.datatype == pcl::PCLPointField::UINT32 ||
         f.datatype == pcl::PCLPointField::INT32))
      return f.offset;
  return std::nullopt;
}

// The attributes of ReadOptions::attributes: fields that are missing are left out.
struct AttributeFields {
  std::optional<std::array<FieldView, 3>> normal;
  std::optional<FieldView> intensity;
  std::optional<std::size_t> rgb;
};

AttributeFields attributeFields(const pcl::PCLPointCloud2& blob) {
  AttributeFields a;
  const auto nx = optionalField(blob, "normal_x"), ny = optionalField(blob, "normal_y"),
             nz = optionalField(blob, "normal_z");
  if (nx && ny && nz) a.normal = std::array<FieldView, 3>{*nx, *ny, *nz};
  a.intensity = optionalField(blob, "intensity");
  a.rgb = colourField(blob);
  return a;
}

void readAttributes(const std::uint8_t* point, const AttributeFields& a, PointSet& set) {
  if (a.normal) {
    Eigen::Vector3d n;
    for (int k = 0; k < 3; ++k) {
      const FieldView& f = (*a.normal)[static_cast<std::size_t>(k)];
      n[k] = readValue(point + f.offset, f.datatype);
    }
    set.normals.push_back(n);
  }
  if (a.intensity)
    set.intensity.push_back(
        static_cast<float>(readValue(point + a.intensity->offset, a.intensity->datatype)));
  if (a.rgb) {
    const std::uint8_t* c = point + *a.rgb;
    set.rgb.push_back({c[2], c[1], c[0]});
  }
}

PointSet fromBlob(const pcl::PCLPointCloud2& blob, const std::string& path, const ReadOptions& options) {
  const std::array<FieldView, 3> fields{findField(blob, "x", path), findField(blob, "y", path),
                                        findField(blob, "z", path)};
  const std::size_t count = static_cast<std::size_t>(blob.width) * blob.height;
  if (blob.data.size() < count * blob.point_step)
    throw InputError(path, 0, 0,
                     "data is shorter than its header says; expected " + std::to_string(count) + " points");
  PointSet set;
  set.source = path;
  set.points.reserve(count);
  set.single_precision = std::all_of(fields.begin(), fields.end(), [](const FieldView& f) {
    return f.datatype == pcl::PCLPointField::FLOAT32;
  });
  const AttributeFields attributes = options.attributes ? attributeFields(blob) : AttributeFields{};
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint8_t* point = blob.data.data() + i * blob.point_step;
    Eigen::Vector3d p;
    for (int axis = 0; axis < 3; ++axis)
      p[axis] = readValue(point + fields[axis].offset, fields[axis].datatype);
    if (!p.allFinite()) {
      ++set.nan_dropped;
      continue;
    }
    set.points.push_back(p);
    readAttributes(point, attributes, set);
  }
  if (set.points.empty())
    throw InputError(path, 0, 0,
                     "holds no finite points (" + std::to_string(set.nan_dropped) +
                         " non-finite dropped); expected at least one x,y,z point");
  return set;
}

}  // namespace

PointSet readWithPcl(const std::string& path, const ReadOptions& options) {
  pcl::PCLPointCloud2 blob;
  Eigen::Vector4f origin = Eigen::Vector4f::Zero();
  Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
  // The same rule as readPclPoints (any letter case): a PLY handed to PCL's PCD reader crashes it.
  std::string ext = path.size() >= 4 ? path.substr(path.size() - 4) : std::string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const bool is_ply = ext == ".ply";
  int status = -1;
  try {
    if (is_ply) {
      int ply_version = 0;
      pcl::PLYReader reader;
      status = reader.read(path, blob, origin, orientation, ply_version);
    } else {
      int pcd_version = 0;
      pcl::PCDReader reader;
      status = reader.read(path, blob, origin, orientation, pcd_version);
    }
  } catch (const std::exception& e) {
    throw InputError(path, 0, 0,
                     std::string("PCL could not read it (") + e.what() + "); expected a well-formed file");
  }
  if (status < 0)
    throw InputError(path, 0, 0,
                     is_ply ? "not a readable PLY file; expected a PLY with x,y,z vertices"
                            : "not a readable PCD file; expected a PCD with x,y,z fields");
  PointSet set = fromBlob(blob, path, options);
  set.organized = blob.height > 1;
  if (origin.head<3>().squaredNorm() > 0) set.viewpoint = origin.head<3>().cast<double>();
  return set;
}

}  // namespace spacecurve::io::detail
