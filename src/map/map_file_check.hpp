#pragma once
// The map files OctoMap writes (.bt: each leaf's state; .ot: every node's log-odds), checked before
// OctoMap reads them. OctoMap's readers recurse once per tree level and trust the file: a chain of
// inner nodes deeper than the tree overflows the stack, a truncated file is read past its end, and a
// .ot's values go into the tree as they are (NaN included). These checks walk the same formats without
// recursion and with every bound tested.

#include <cstdint>
#include <filesystem>
#include <string>

namespace fovx {

enum class MapFileFormat { bt, ot };

struct MapFileSummary {
  MapFileFormat format = MapFileFormat::bt;
  std::string id;  ///< "OcTree"
  double resolution_m = 0.0;
  std::uint64_t nodes = 0;  ///< in the data, equal to the header's size
};

/// The .bt file's header (the first line OctoMap writes, then `id`, `size`, `res` and `data` lines,
/// comments allowed) and its tree (two bytes per inner node, two bits per child: 00 unknown,
/// 01 occupied, 10 free, 11 inner; depth first). A FileError names the file and the header line or the
/// data's byte when the header is malformed, the id is not OcTree, the resolution is not finite and
/// positive, an inner node lies at depth 16 or deeper, the data end early, or their node count differs
/// from the header's size.
MapFileSummary checked_bt_file(const std::filesystem::path& file);

/// The .ot file's header (as for .bt, under OctoMap's first line "# Octomap OcTree file") and its tree
/// (per node depth first: its log-odds as a 4-byte float, then a byte whose bit i says child i follows).
/// A FileError as for checked_bt_file, and also when a value is not finite or a node at depth 16 (a
/// leaf of the finest level) has children.
MapFileSummary checked_ot_file(const std::filesystem::path& file);

/// checked_bt_file or checked_ot_file, chosen by the file's first line (not its name); a FileError
/// when it is neither.
MapFileSummary checked_map_file(const std::filesystem::path& file);

}  // namespace fovx
