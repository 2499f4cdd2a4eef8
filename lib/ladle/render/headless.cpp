// SPDX-License-Identifier: MIT
#include "ladle/render/headless.hpp"

#include <X11/Xlib.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

namespace ladle::render {
namespace {

bool server_answers(const char* display) {
  if (!display || !*display) return false;
  Display* d = XOpenDisplay(display);
  if (!d) return false;
  XCloseDisplay(d);
  return true;
}

/// Starts `Xvfb -displayfd`; returns its pid and display number (it prints the number it chose).
int start_xvfb(std::string* name) {
  int fds[2];
  if (pipe(fds) != 0) throw RenderUnavailable("pictures: cannot make a pipe for Xvfb");
  const pid_t pid = fork();
  if (pid < 0) throw RenderUnavailable("pictures: cannot start Xvfb (fork failed)");
  if (pid == 0) {
    close(fds[0]);
    const int null = open("/dev/null", O_RDWR);
    if (null >= 0) {
      dup2(null, 0);
      dup2(null, 1);
      dup2(null, 2);
    }
    prctl(PR_SET_PDEATHSIG, SIGTERM);  // a crashed ladle-post leaves no server behind
    const std::string fd = std::to_string(fds[1]);
    // 2048 x 2048: the largest picture; depth 24 for true colour; no TCP listener. -noreset:
    // an X server resets when its last client leaves and refuses connections meanwhile
    // (ECONNRESET), which failed one VTK window in six that followed another's closing.
    execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "2048x2048x24", "-nolisten", "tcp", "-noreset",
           static_cast<char*>(nullptr));
    _exit(127);
  }
  close(fds[1]);
  std::string number;
  pollfd p{fds[0], POLLIN, 0};
  for (int waited_ms = 0; waited_ms < 20000;) {  // a cold llvmpipe start takes about a second
    const int r = poll(&p, 1, 200);
    if (r < 0) break;
    if (r == 0) {
      waited_ms += 200;
      continue;
    }
    char c;
    const ssize_t n = read(fds[0], &c, 1);
    if (n <= 0 || c == '\n') break;
    number += c;
  }
  close(fds[0]);
  if (number.empty()) {
    kill(pid, SIGTERM);
    waitpid(pid, nullptr, 0);
    throw RenderUnavailable(
        "pictures: no X display and Xvfb did not start (install Debian's xvfb, or pass --no-pictures)");
  }
  *name = ":" + number;
  return int(pid);
}

}  // namespace

HeadlessDisplay::HeadlessDisplay() {
  const char* current = std::getenv("DISPLAY");
  had_previous_ = current != nullptr;
  if (current) previous_ = current;
  if (server_answers(current)) {
    name_ = current;
    return;
  }
  xvfb_pid_ = start_xvfb(&name_);
  setenv("DISPLAY", name_.c_str(), 1);
  if (!server_answers(name_.c_str())) {
    stop();
    throw RenderUnavailable("pictures: Xvfb started on " + name_ + " but does not answer");
  }
}

HeadlessDisplay::~HeadlessDisplay() { stop(); }

void HeadlessDisplay::stop() {
  if (xvfb_pid_ > 0) {
    kill(pid_t(xvfb_pid_), SIGTERM);
    waitpid(pid_t(xvfb_pid_), nullptr, 0);
    xvfb_pid_ = -1;
    if (had_previous_) setenv("DISPLAY", previous_.c_str(), 1);
    else unsetenv("DISPLAY");
  }
}

}  // namespace ladle::render
