// PCD point clouds through PCL's writer (header, binary_compressed). Needs libpcl_io: built into the library
// and into the command line's module spacecurve_pcl_io.so (pcl_io.h).
#include <cstring>
#include <limits>
#include <string>

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include "float_text.h"
#include "pcl_io.h"
#include "spacecurve/common/error.h"

namespace spacecurve::io::detail {
namespace {

// The set as a PCL blob: float32 x y z [normal_x normal_y normal_z] [intensity] [rgb as packed uint32].
pcl::PCLPointCloud2 toBlob(const PointSet& set) {
  pcl::PCLPointCloud2 blob;
  const auto add = [&](const std::string& name, std::uint8_t type) {
    pcl::PCLPointField f;
    f.name = name;
    f.offset = blob.point_step;
    f.datatype = type;
    f.count = 1;
    blob.fields.push_back(f);
    blob.point_step += 4;
  };
  for (const char* n : {"x", "y", "z"}) add(n, pcl::PCLPointField::FLOAT32);
  if (!set.normals.empty())
    for (const char* n : {"normal_x", "normal_y", "normal_z"}) add(n, pcl::PCLPointField::FLOAT32);
  if (!set.intensity.empty()) add("intensity", pcl::PCLPointField::FLOAT32);
  if (!set.rgb.empty()) add("rgb", pcl::PCLPointField::UINT32);
  // PCL's blob counts its bytes in 32 bits (row_step = point_step * width).
  if (set.points.size() > std::numeric_limits<std::uint32_t>::max() / blob.point_step)
    throw OutputError("a PCD of " + std::to_string(set.points.size()) + " points of " +
                      std::to_string(blob.point_step) + " bytes is over PCL's 4 GiB limit; expected at most " +
                      std::to_string(std::numeric_limits<std::uint32_t>::max() / blob.point_step) +
                      " points (write .xyz or .csv instead)");
  blob.width = static_cast<std::uint32_t>(set.points.size());
  blob.height = 1;
  blob.is_dense = true;
  blob.row_step = blob.point_step * blob.width;
  blob.data.resize(static_cast<std::size_t>(blob.row_step));
  for (std::size_t i = 0; i < set.points.size(); ++i) {
    std::uint8_t* at = blob.data.data() + i * blob.point_step;
    const auto put = [&](float v) {
      std::memcpy(at, &v, 4);
      at += 4;
    };
    for (int k = 0; k < 3; ++k) put(static_cast<float>(set.points[i][k]));
    if (!set.normals.empty())
      for (int k = 0; k < 3; ++k) put(static_cast<float>(set.normals[i][k]));
    if (!set.intensity.empty()) put(set.intensity[i]);
    if (!set.rgb.empty()) {
      const auto& c = set.rgb[i];
      const std::uint32_t packed = (std::uint32_t{c[0]} << 16) | (std::uint32_t{c[1]} << 8) | c[2];
      std::memcpy(at, &packed, 4);
    }
  }
  return blob;
}

}  // namespace

void writePcdWithPcl(const PointSet& set, std::ostream& out, PcdFormat format) {
  const pcl::PCLPointCloud2 blob = toBlob(set);
  Eigen::Vector4f origin = Eigen::Vector4f::Zero();
  if (set.viewpoint) origin.head<3>() = set.viewpoint->cast<float>();
  const Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
  pcl::PCDWriter writer;
  if (format == PcdFormat::kBinaryCompressed) {
    if (writer.writeBinaryCompressed(out, blob, origin, orientation) != 0)
      throw OutputError("PCL could not compress the cloud");
    return;
  }
  if (format == PcdFormat::kBinary) {
    out << writer.generateHeaderBinary(blob, origin, orientation) << "DATA binary\n";
    out.write(reinterpret_cast<const char*>(blob.data.data()), static_cast<std::streamsize>(blob.data.size()));
    return;
  }
  out << writer.generateHeaderASCII(blob, origin, orientation) << "DATA ascii\n";
  std::string row;
  for (std::size_t i = 0; i < set.points.size(); ++i) {  // float32 values, printed exactly
    row.clear();
    for (int k = 0; k < 3; ++k) row += (k ? " " : "") + formatFloat(static_cast<float>(set.points[i][k]));
    if (!set.normals.empty())
      for (int k = 0; k < 3; ++k) row += ' ' + formatFloat(static_cast<float>(set.normals[i][k]));
    if (!set.intensity.empty()) row += ' ' + formatFloat(set.intensity[i]);
    if (!set.rgb.empty()) {
      const auto& c = set.rgb[i];
      row += ' ' + std::to_string((std::uint32_t{c[0]} << 16) | (std::uint32_t{c[1]} << 8) | c[2]);
    }
    out << row << '\n';
  }
}

}  // namespace spacecurve::io::detail
