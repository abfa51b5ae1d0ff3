// Fuzzes the PCD layer: io::readPclPoints on a .pcd, i.e. our header check (detail::checkPcdHeader), then
// PCL's PCDReader, then the field extraction. A typed spacecurve::Error is the expected answer to a bad file.
#include <cstddef>
#include <cstdint>

#include "fuzz_file.h"
#include "spacecurve/common/error.h"
#include "spacecurve/io/point_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = spacecurve::fuzz::writeScratch(data, size, ".pcd");
  try {
    const spacecurve::io::PointSet set = spacecurve::io::readPclPoints(path);
    if (set.points.empty()) __builtin_trap();
    for (const auto& p : set.points)
      if (!p.allFinite()) __builtin_trap();
  } catch (const spacecurve::Error&) {
  }
  return 0;
}
