#pragma once
/// \file spike_filter.h
/// \brief Targets off the curve that the ordering threaded onto it: the path goes out to them and comes
/// back (a spike), which no smooth curve through the others does.

#include <cstddef>
#include <vector>

#include "spacecurve/common/types.h"

namespace spacecurve::curves {

/// \brief Options of findSpikes.
struct SpikeConfig {
  double min_turn_deg = 150.0;  ///< the path turns back by at least this at a spike (degrees)
  /// A spike stands at least this far from the chord of its two neighbours (input units; e.g. 5 noise
  /// sigmas), and farther from it than that chord is long.
  double min_height = 0.0;
  /// An open curve's end is a spike where its step leaves the line of the next two targets by at least this
  /// (degrees) and it stands off that line by more than min_height and their spacing (180: ends never are).
  double min_end_turn_deg = 60.0;
};

/// \brief Positions (in `ordered`) of the targets where the path turns back by more than min_turn_deg and
/// that stand off the chord of their neighbours by more than both min_height and the chord's length; and an
/// open curve's end that leaves the line of the next two by over min_end_turn_deg and stands off it by more
/// than min_height and their spacing (an outlier the surface fit could not see, on a seam that fits many
/// cylinders). Ascending; no two neighbours (of two in a row, the higher one).
std::vector<std::size_t> findSpikes(const Points3& ordered, bool closed, const SpikeConfig& config = {});

}  // namespace spacecurve::curves
