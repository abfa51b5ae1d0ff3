#pragma once
// An X display for VTK's off-screen rendering: $DISPLAY when it works, else a private Xvfb. Not public.

#include <string>

#include <sys/types.h>

namespace spacecurve::render::detail {

/// \brief Makes `$DISPLAY` name a working X server while it lives: keeps the caller's when it opens,
/// otherwise starts `Xvfb -displayfd` (a free display number, no TCP) and stops it on destruction.
/// \throws OutputError when there is neither.
class ScopedDisplay {
 public:
  ScopedDisplay();
  ~ScopedDisplay();
  ScopedDisplay(const ScopedDisplay&) = delete;
  ScopedDisplay& operator=(const ScopedDisplay&) = delete;
  /// The display in use, e.g. ":0" or ":42" (the started Xvfb).
  const std::string& name() const { return name_; }
  bool startedXvfb() const { return xvfb_ > 0; }

 private:
  std::string name_;
  std::string previous_;  ///< $DISPLAY before, restored on destruction
  bool had_previous_ = false;
  pid_t xvfb_ = -1;
};

}  // namespace spacecurve::render::detail
