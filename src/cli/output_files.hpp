#pragma once
// Writing the CLI's result files with their failures reported: a stream's writes succeeded only if
// closing (and so flushing) it did too; JSON, pictures and maps are written atomically
// (core/atomic_file.hpp).

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace fovx::cli {

/// Closes out; a FileError naming file if any write or the close failed.
void close_checked(std::ofstream& out, const std::filesystem::path& file);

/// Before a command computes anything: a FileError naming the first output that fovx may not replace
/// (a directory, a symbolic link, a FIFO or a device: require_replaceable_file) or that names the same
/// file as another output (which would overwrite it).
void check_output_paths(const std::vector<std::filesystem::path>& outputs);

/// j, indented by 2, and a newline: the text of every JSON file fovx writes.
std::string json_text(const nlohmann::ordered_json& j);

/// json_text(j), atomically; a FileError naming file on failure.
void write_json(const std::filesystem::path& file, const nlohmann::ordered_json& j);

/// The image encoded as PNG; a FileError naming file when it cannot be.
std::string png_bytes(const std::filesystem::path& file, const cv::Mat& image);

/// The image as PNG, atomically; a FileError naming file on failure.
void write_png(const std::filesystem::path& file, const cv::Mat& image);

/// The image in the format of file's extension (as cv::imwrite chooses it), atomically; a FileError
/// naming file for an extension OpenCV cannot encode or a failed write.
void write_image(const std::filesystem::path& file, const cv::Mat& image);

}  // namespace fovx::cli
