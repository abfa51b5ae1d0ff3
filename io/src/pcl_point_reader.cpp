// PCD and PLY through PCL's readers, into PCL-free PointSet.
#include <cmath>
#include <cstring>

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include "spacecurve/common/error.h"
#include "spacecurve/io/point_reader.h"
#include "pcl_header_check.h"

namespace spacecurve::io {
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
      throw InputError(path, 0, 0, "field '" + name + "' is not float or double; expected floating x,y,z");
    return {f.offset, f.datatype};
  }
  throw InputError(path, 0, 0, "has no field '" + name + "'; expected fields x, y and z");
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

PointSet fromBlob(const pcl::PCLPointCloud2& blob, const std::string& path) {
  const std::array<FieldView, 3> fields{findField(blob, "x", path), findField(blob, "y", path),
                                        findField(blob, "z", path)};
  const std::size_t count = static_cast<std::size_t>(blob.width) * blob.height;
  if (blob.data.size() < count * blob.point_step)
    throw InputError(path, 0, 0, "data is shorter than its header says; expected " + std::to_string(count) + " points");
  PointSet set;
  set.source = path;
  set.points.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const std::uint8_t* point = blob.data.data() + i * blob.point_step;
    Eigen::Vector3d p;
    for (int axis = 0; axis < 3; ++axis) p[axis] = readValue(point + fields[axis].offset, fields[axis].datatype);
    if (!p.allFinite()) {
      ++set.nan_dropped;
      continue;
    }
    set.points.push_back(p);
  }
  set.group.assign(set.points.size(), 0);
  if (set.points.empty())
    throw InputError(path, 0, 0,
                     "holds no finite points (" + std::to_string(set.nan_dropped) +
                         " non-finite dropped); expected at least one x,y,z point");
  return set;
}

}  // namespace

PointSet readPclPoints(const std::string& path) {
  pcl::PCLPointCloud2 blob;
  Eigen::Vector4f origin = Eigen::Vector4f::Zero();
  Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
  const bool is_ply = path.size() >= 4 && (path.compare(path.size() - 4, 4, ".ply") == 0 ||
                                           path.compare(path.size() - 4, 4, ".PLY") == 0);
  if (is_ply) {
    detail::checkPlyHeader(path);
  } else {
    detail::checkPcdHeader(path);
  }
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
    throw InputError(path, 0, 0, std::string("PCL could not read it (") + e.what() + "); expected a well-formed file");
  }
  if (status < 0)
    throw InputError(path, 0, 0, is_ply ? "not a readable PLY file; expected a PLY with x,y,z vertices"
                                        : "not a readable PCD file; expected a PCD with x,y,z fields");
  PointSet set = fromBlob(blob, path);
  if (origin.head<3>().squaredNorm() > 0) set.viewpoint = origin.head<3>().cast<double>();
  return set;
}

}  // namespace spacecurve::io
