#include "cli/output_files.hpp"

#include <opencv2/imgcodecs.hpp>

#include "core/file_error.hpp"

namespace fovx::cli {

void close_checked(std::ofstream& out, const std::filesystem::path& file) {
  out.close();
  if (out.fail()) throw FileError(file, 0, "", "cannot be written");
}

void write_json(const std::filesystem::path& file, const nlohmann::ordered_json& j) {
  std::ofstream out(file);
  out << j.dump(2) << "\n";
  close_checked(out, file);
}

void write_png(const std::filesystem::path& file, const cv::Mat& image) {
  if (!cv::imwrite(file.string(), image)) throw FileError(file, 0, "", "cannot be written");
}

}  // namespace fovx::cli
