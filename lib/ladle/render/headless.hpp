// SPDX-License-Identifier: MIT
#pragma once
/// An X display for VTK's OpenGL renderer on a machine without a screen. Debian 12's VTK 9.1
/// renders through GLX only (no EGL, no OSMesa build), so a headless run needs an X server:
/// this uses $DISPLAY when a server answers there, and otherwise starts Xvfb (Debian `xvfb`,
/// Mesa's llvmpipe) on a free display number and stops it again.
#include <stdexcept>
#include <string>

namespace ladle::render {

/// Why no picture can be rendered here, in one line (no X server and no Xvfb, say).
class RenderUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class HeadlessDisplay {
 public:
  /// Finds or starts a display and points $DISPLAY at it. Throws RenderUnavailable.
  HeadlessDisplay();
  ~HeadlessDisplay();
  HeadlessDisplay(const HeadlessDisplay&) = delete;
  HeadlessDisplay& operator=(const HeadlessDisplay&) = delete;

  const std::string& name() const { return name_; }  ///< ":N"
  bool started_xvfb() const { return xvfb_pid_ > 0; }

 private:
  void stop();  ///< ends the Xvfb this started, and restores $DISPLAY
  int xvfb_pid_ = -1;
  std::string name_;
  std::string previous_;      ///< $DISPLAY before, restored at the end
  bool had_previous_ = false;
};

}  // namespace ladle::render
