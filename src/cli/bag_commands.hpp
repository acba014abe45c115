#pragma once
// fovx import-bag and fovx export-bag (docs/rosbag.md): a ROS1 bag into a dataset and back.

#include <iosfwd>
#include <string>

#include "fovx/rosbag/bag_export.hpp"
#include "fovx/rosbag/bag_import.hpp"

namespace fovx::cli {

struct ImportBagRequest {
  std::string bag;
  std::string output_dir;  ///< empty with list
  bool list = false;       ///< only print the bag's topics
  bool quiet = false;
  rosbag_io::ImportOptions options;
};

/// Imports the bag and checks the dataset written as fovx dataset check does; or lists the topics.
int run_import_bag(const ImportBagRequest& request, std::ostream& out, std::ostream& err);

struct ExportBagRequest {
  std::string dataset_dir;
  std::string output_bag;
  bool quiet = false;
  rosbag_io::ExportOptions options;
};

/// Exports a dataset (checked first, as every consuming command does) into a bag.
int run_export_bag(const ExportBagRequest& request, std::ostream& out, std::ostream& err);

}  // namespace fovx::cli
