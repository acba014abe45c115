#include "map/map_view.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace fovx {
namespace {

struct Voxel {
  double north, east, up, size, p;
};

// The JET colour of p from 0.5 (blue) to 1 (red).
cv::Scalar colour_of(double p) {
  const cv::Vec3b c = jet_colour((p - 0.5) * 2.0);
  return cv::Scalar(c[0], c[1], c[2]);
}

// One view: horizontal axis h, vertical axis v (up in the picture), depth d (larger in front).
cv::Mat view(std::vector<Voxel> voxels, double Voxel::*h, double Voxel::*v, double Voxel::*d, double scale,
             double h0, double v0, int width, int height) {
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  std::sort(voxels.begin(), voxels.end(), [d](const Voxel& a, const Voxel& b) { return a.*d < b.*d; });
  for (const Voxel& x : voxels) {
    const int left = static_cast<int>(std::floor((x.*h - 0.5 * x.size - h0) * scale));
    const int top = height - static_cast<int>(std::ceil((x.*v + 0.5 * x.size - v0) * scale));
    const int side = std::max(1, static_cast<int>(std::lround(x.size * scale)));
    cv::rectangle(image, cv::Rect(left, top, side, side), colour_of(x.p), cv::FILLED);
  }
  return image;
}

}  // namespace

cv::Vec3b jet_colour(double share) {
  static const cv::Mat table = [] {
    cv::Mat ramp(1, 256, CV_8UC1), colours;
    for (int i = 0; i < 256; ++i) ramp.at<unsigned char>(0, i) = static_cast<unsigned char>(i);
    cv::applyColorMap(ramp, colours, cv::COLORMAP_JET);
    return colours;
  }();
  return table.at<cv::Vec3b>(0, static_cast<int>(std::lround(std::clamp(share, 0.0, 1.0) * 255.0)));
}

cv::Mat occupancy_views(const octomap::OcTree& map) {
  std::vector<Voxel> voxels;
  for (auto it = map.begin_leafs(), end = map.end_leafs(); it != end; ++it) {
    if (!map.isNodeOccupied(*it)) continue;
    const auto c = it.getCoordinate();
    voxels.push_back(Voxel{c.x(), c.y(), -c.z(), it.getSize(), it->getOccupancy()});
  }
  if (voxels.empty()) {
    cv::Mat image(120, 400, CV_8UC3, cv::Scalar(255, 255, 255));
    cv::putText(image, "no occupied cells", cv::Point(20, 60), cv::FONT_HERSHEY_SIMPLEX, 0.8, cv::Scalar(0, 0, 0), 2);
    return image;
  }
  double n0 = 1e300, n1 = -1e300, e0 = 1e300, e1 = -1e300, u0 = 1e300, u1 = -1e300;
  for (const Voxel& x : voxels) {
    n0 = std::min(n0, x.north - x.size), n1 = std::max(n1, x.north + x.size);
    e0 = std::min(e0, x.east - x.size), e1 = std::max(e1, x.east + x.size);
    u0 = std::min(u0, x.up - x.size), u1 = std::max(u1, x.up + x.size);
  }
  // At most 900 pixels along the largest extent, whatever the map's size.
  const double scale = std::min(900.0 / std::max({n1 - n0, e1 - e0, u1 - u0}), 200.0);
  const int width = static_cast<int>((e1 - e0) * scale) + 1, height = static_cast<int>((n1 - n0) * scale) + 1;
  // Top view: east to the right, north up, the highest cell in front.
  const cv::Mat top = view(voxels, &Voxel::east, &Voxel::north, &Voxel::up, scale, e0, n0, width, height);
  // Side view from the east: north to the right, up, the easternmost cell in front.
  const cv::Mat side = view(voxels, &Voxel::north, &Voxel::up, &Voxel::east, scale, n0, u0,
                            static_cast<int>((n1 - n0) * scale) + 1, static_cast<int>((u1 - u0) * scale) + 1);
  const int total_width = std::max({top.cols, side.cols, 420});
  cv::Mat out(top.rows + side.rows + 70, total_width, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(out, "top view (north up)", cv::Point(5, 15), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1);
  top.copyTo(out(cv::Rect(0, 20, top.cols, top.rows)));
  cv::putText(out, "side view (north to the right, up)", cv::Point(5, top.rows + 35), cv::FONT_HERSHEY_SIMPLEX, 0.45,
              cv::Scalar(0, 0, 0), 1);
  side.copyTo(out(cv::Rect(0, top.rows + 40, side.cols, side.rows)));
  for (int k = 0; k <= 100; ++k) {
    cv::line(out, cv::Point(150 + 2 * k, out.rows - 15), cv::Point(150 + 2 * k, out.rows - 5), colour_of(0.5 + k / 200.0), 2);
  }
  cv::putText(out, "p = 0.5", cv::Point(90, out.rows - 5), cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 1);
  cv::putText(out, "1.0", cv::Point(356, out.rows - 5), cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 1);
  return out;
}

}  // namespace fovx
