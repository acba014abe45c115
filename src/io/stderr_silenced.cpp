#include "fovx/io/stderr_silenced.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>

namespace fovx {

StderrSilenced::StderrSilenced() {
  std::cerr.flush();
  std::fflush(stderr);
  const int null = open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (null < 0) return;  // then OctoMap's lines are seen, nothing worse
  saved_stderr_ = dup(STDERR_FILENO);
  if (saved_stderr_ >= 0 && dup2(null, STDERR_FILENO) < 0) {
    close(saved_stderr_);
    saved_stderr_ = -1;
  }
  close(null);
}

StderrSilenced::~StderrSilenced() {
  if (saved_stderr_ < 0) return;
  std::cerr.flush();
  std::fflush(stderr);
  dup2(saved_stderr_, STDERR_FILENO);
  close(saved_stderr_);
}

}  // namespace fovx
