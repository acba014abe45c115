#pragma once
// What the libFuzzer harnesses share (tests/fuzz/README.md): the policy that only fovx's own errors may
// leave a parser, and a scratch copy of fixtures/fuzz/dataset-template/ whose files the dataset
// harnesses overwrite with their input.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "fovx/conformance/json_io.hpp"
#include "fovx/core/file_error.hpp"
#include "fovx/core/invalid_argument.hpp"

namespace fovx::fuzz {

/// A fresh directory for this process (under /dev/shm when it exists, so that writing an input costs no disk).
std::filesystem::path scratch_directory();

/// Writes size bytes of data to file, replacing it.
void write_input(const std::filesystem::path& file, const std::uint8_t* data, std::size_t size);

/// Runs body; fovx's documented errors (InvalidArgument, FileError, ProtocolError) are the expected
/// answer to bad input and are swallowed; any other exception escapes, and libFuzzer reports it.
template <typename Body>
void expecting_only_fovx_errors(Body&& body) {
  try {
    body();
  } catch (const InvalidArgument&) {
  } catch (const FileError&) {
  } catch (const conformance::ProtocolError&) {
  }
}

/// Overwrites relative_file of a scratch copy of the dataset template with the input, reads the
/// dataset (with every image opened when verify_images), and maps what was read as `fovx map` does
/// (its rays into a C(4) map).
void read_dataset_with(const std::string& relative_file, const std::uint8_t* data, std::size_t size, bool verify_images);

}  // namespace fovx::fuzz
