#include "fovx/cli/output_files.hpp"

#include <opencv2/imgcodecs.hpp>

#include "fovx/core/atomic_file.hpp"
#include "fovx/core/file_error.hpp"

namespace fovx::cli {

void close_checked(std::ofstream& out, const std::filesystem::path& file) {
  out.close();
  if (out.fail()) throw FileError(file, 0, "", "cannot be written");
}

std::string json_text(const nlohmann::ordered_json& j) { return j.dump(2) + "\n"; }

void write_json(const std::filesystem::path& file, const nlohmann::ordered_json& j) { write_file_atomically(file, json_text(j)); }

void check_output_paths(const std::vector<std::filesystem::path>& outputs) {
  for (std::size_t k = 0; k < outputs.size(); ++k) {
    require_replaceable_file(outputs[k]);
    for (std::size_t j = 0; j < k; ++j) {
      if (std::filesystem::absolute(outputs[j]).lexically_normal() == std::filesystem::absolute(outputs[k]).lexically_normal()) {
        throw FileError(outputs[k], 0, "", "is named for two outputs; one would overwrite the other");
      }
    }
  }
}

namespace {

std::string encoded_as(const std::filesystem::path& file, const cv::Mat& image, const std::string& extension) {
  std::vector<unsigned char> encoded;
  bool ok = false;
  try {
    ok = !image.empty() && cv::imencode(extension, image, encoded);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok) throw FileError(file, 0, "", "cannot be encoded as '" + extension + "'");
  return std::string(encoded.begin(), encoded.end());
}

void write_encoded(const std::filesystem::path& file, const cv::Mat& image, const std::string& extension) {
  check_output_paths({file});
  write_file_atomically(file, encoded_as(file, image, extension));
}

}  // namespace

std::string png_bytes(const std::filesystem::path& file, const cv::Mat& image) { return encoded_as(file, image, ".png"); }

void write_png(const std::filesystem::path& file, const cv::Mat& image) { write_encoded(file, image, ".png"); }

void write_image(const std::filesystem::path& file, const cv::Mat& image) { write_encoded(file, image, file.extension().string()); }

}  // namespace fovx::cli
