#include "fovx/edges/segmentation_check.hpp"

#include <algorithm>

#include "fovx/core/index.hpp"
#include "fovx/core/invalid_argument.hpp"

namespace fovx {
namespace {

bool inside(const cv::Point& p, cv::Size size) { return p.x >= 0 && p.y >= 0 && p.x < size.width && p.y < size.height; }

// Flood fill over the pixels the segment owns, from the first of them; connected when it reaches all.
// Pixels outside the image are owned by no segment (they are reported as outside), so they neither
// start the fill nor count against it.
bool is_connected(const std::vector<cv::Point>& segment, const cv::Mat& owner, int id) {
  std::size_t owned = 0;
  for (const cv::Point& p : segment) owned += inside(p, owner.size()) ? 1U : 0U;
  if (owned == 0) return true;
  const cv::Point start = *std::find_if(segment.begin(), segment.end(), [&](const cv::Point& p) { return inside(p, owner.size()); });
  cv::Mat seen = cv::Mat::zeros(owner.size(), CV_8U);
  std::vector<cv::Point> stack{start};
  seen.at<uchar>(start) = 1;
  std::size_t reached = 0;
  while (!stack.empty()) {
    const cv::Point p = stack.back();
    stack.pop_back();
    ++reached;
    for (const cv::Point d : {cv::Point(1, 0), cv::Point(-1, 0), cv::Point(0, 1), cv::Point(0, -1)}) {
      const cv::Point q = p + d;
      if (inside(q, owner.size()) && !seen.at<uchar>(q) && owner.at<int>(q) == id) {
        seen.at<uchar>(q) = 1;
        stack.push_back(q);
      }
    }
  }
  return reached == owned;
}

}  // namespace

SegmentationCheck check_segmentation(const Segments& segments, cv::Size image_size) {
  if (image_size.width <= 0 || image_size.height <= 0) throw InvalidArgument("image_size", "must be positive");
  // One owner label per pixel: the limit keeps a declared size from allocating more than 400 MB.
  if (static_cast<double>(image_size.width) * image_size.height > 1e8) {
    throw InvalidArgument("image_size", "must hold at most 10⁸ pixels");
  }
  SegmentationCheck check;
  cv::Mat owner(image_size, CV_32S, cv::Scalar(-1));
  std::vector<bool> listed_twice(segments.size(), false);
  for (int id = 0; id < static_cast<int>(segments.size()); ++id) {
    for (const cv::Point& p : segments[to_index(id)]) {
      if (!inside(p, image_size)) {
        check.outside.push_back(p);
        continue;
      }
      int& o = owner.at<int>(p);
      if (o >= 0) {
        check.overlapping.push_back(p);
        listed_twice[to_index(id)] = true;
      } else {
        o = id;
      }
    }
  }
  for (int v = 0; v < image_size.height; ++v) {
    for (int u = 0; u < image_size.width; ++u) {
      if (owner.at<int>(v, u) < 0) check.unassigned.emplace_back(u, v);
    }
  }
  for (int id = 0; id < static_cast<int>(segments.size()); ++id) {
    if (!listed_twice[to_index(id)] && !is_connected(segments[to_index(id)], owner, id)) check.disconnected.push_back(id);
  }
  return check;
}

}  // namespace fovx
