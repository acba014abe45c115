#pragma once
// Writing the CLI's result files with their failures reported: a stream's writes succeeded only if
// closing (and so flushing) it did too.

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

namespace fovx::cli {

/// Closes out; a FileError naming file if any write or the close failed.
void close_checked(std::ofstream& out, const std::filesystem::path& file);

/// j, indented by 2, and a newline; a FileError naming file on failure.
void write_json(const std::filesystem::path& file, const nlohmann::ordered_json& j);

/// The image as PNG; a FileError naming file on failure.
void write_png(const std::filesystem::path& file, const cv::Mat& image);

}  // namespace fovx::cli
