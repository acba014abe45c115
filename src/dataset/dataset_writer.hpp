#pragma once
// Writes the files of docs/dataset.md. Numbers are written in a fixed, locale-free form so that the
// same data always give the same bytes.

#include <filesystem>
#include <nlohmann/json.hpp>

#include "fovx/dataset/dataset.hpp"

namespace fovx::dataset {

/// The image file name of frame index inside camera/.
std::string frame_image_name(int index);

/// The JSON form of manifest.json (docs/dataset.md); a "truth" member when m.has_truth.
nlohmann::ordered_json manifest_json(const Manifest& m);

/// The JSON form of a rigid transform: translation and rotation matrix (rows).
nlohmann::ordered_json transform_json(const Mat4& T);

/// manifest.json, laser/scans.csv, camera/frames.csv and navigation.csv (the images are written by
/// whoever makes them, under camera/ with frame_image_name).
void write_dataset_tables(const std::filesystem::path& directory, const Dataset& dataset);

/// truth/: extrinsics.json, beam_poses.csv, exposure_poses.csv and the scene description.
void write_truth(const std::filesystem::path& directory, const Truth& truth, const nlohmann::json& scene);

}  // namespace fovx::dataset
