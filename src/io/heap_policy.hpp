#pragma once
// How a long batch run (mapping, fusion over hundreds of frames) asks the C library to keep memory.

namespace fovx {

/// Keeps freed blocks of up to 32 MiB in the process for reuse and returns free memory at the top of
/// the heap to the system only beyond 128 MiB. Without it glibc gives each camera frame's working
/// images (2.4 MiB each as doubles) back to the system when the frame is done and takes fresh,
/// zero-filled pages for the next: on meadow the cooperative fusion took 12.0 s instead of 4.4 s
/// (three times the page faults). Results do not depend on it. No effect outside glibc.
void keep_freed_memory_for_reuse();

}  // namespace fovx
