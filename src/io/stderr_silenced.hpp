#pragma once
// A stretch of code whose stderr goes nowhere: OctoMap's file reading and writing print progress
// lines of their own there (" done.", "Reading binary octree type OcTree"), and fovx says itself
// what it read and wrote.

namespace fovx {

/// While it lives, whatever is written to the process's stderr (file descriptor 2) goes nowhere.
/// For the span of one library call only, in single-threaded code that prints nothing of its own.
class StderrSilenced {
public:
  StderrSilenced();
  ~StderrSilenced();
  StderrSilenced(const StderrSilenced&) = delete;
  StderrSilenced& operator=(const StderrSilenced&) = delete;

private:
  int saved_stderr_ = -1;
};

}  // namespace fovx
