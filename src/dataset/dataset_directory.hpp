#pragma once
// How a dataset directory is (re)written, by the simulator and by the bag import alike: the new dataset
// is built beside the old one and takes its place only when it is complete, and only an empty
// directory or a fovx dataset is ever replaced (docs/dataset.md, "Writing a dataset").

#include <filesystem>
#include <functional>

namespace fovx::dataset {

/// Calls write(staging) with a fresh directory beside directory, then puts it in directory's place; the
/// files of the old directory that are not dataset parts move into the new one. Throws FileError when
/// directory exists and is neither empty nor a fovx dataset; a failure inside write leaves directory as
/// it was.
void write_dataset_directory(const std::filesystem::path& directory,
                             const std::function<void(const std::filesystem::path& staging)>& write);

/// Whether file is, or lies inside, a part of the dataset at directory (camera/, laser/, truth/,
/// pictures/, the manifest, the navigation table): what a rewrite of directory replaces. An input there
/// would be lost with the old dataset; the bag import refuses one.
bool lies_in_dataset_part(const std::filesystem::path& file, const std::filesystem::path& directory);

}  // namespace fovx::dataset
