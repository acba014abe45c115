#include "fovx/pipeline/fusion_run_inputs.hpp"

#include "fovx/dataset/frame_image.hpp"

namespace fovx {

DatasetFusionInputs FusionRunInputs::inputs() const {
  return DatasetFusionInputs{data,        scans,
                             *navigation, Transform<frame::b, frame::c>::from_matrix(data.manifest.T_b_from_c, "T_b_from_c"),
                             snapshot,    LaserBufferParameters{buffered_scans}};
}

double FusionRunInputs::data_duration_s() const {
  return data.scans.back().t_start_s - data.scans.front().t_start_s + data.manifest.laser.scan_period_s;
}

FrameImageSource checked_frame_images(const dataset::Dataset& data) {
  return [&data](const dataset::CameraFrame& frame) { return dataset::read_frame_image(frame.image, data.manifest.camera); };
}

}  // namespace fovx
