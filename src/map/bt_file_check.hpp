#pragma once
// A .bt file checked before OctoMap reads it. OctoMap's reader recurses once per tree level and trusts
// the file: a chain of inner nodes deeper than the tree overflows the stack, a truncated file is read
// past its end. This check walks the same format without recursion and with every bound tested.

#include <cstdint>
#include <filesystem>
#include <string>

namespace fovx {

struct BtFileSummary {
  std::string id;                ///< "OcTree"
  double resolution_m = 0.0;
  std::uint64_t nodes = 0;       ///< in the data, equal to the header's size
};

/// The .bt file's header (the first line OctoMap writes, then `id`, `size`, `res` and `data` lines,
/// comments allowed) and its tree (two bytes per inner node, two bits per child: 00 unknown,
/// 01 occupied, 10 free, 11 inner; depth first). A FileError names the file and the header line or the
/// data's byte when the header is malformed, the id is not OcTree, the resolution is not finite and
/// positive, an inner node lies at depth 16 or deeper, the data end early, or their node count differs
/// from the header's size.
BtFileSummary checked_bt_file(const std::filesystem::path& file);

}  // namespace fovx
