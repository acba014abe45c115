#include "fovx/rosbag/bag_file_check.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "fovx/core/file_error.hpp"

namespace fovx::rosbag_io {
namespace {

namespace fs = std::filesystem;

constexpr char kMagic[] = "#ROSBAG V2.0\n";
constexpr std::size_t kMagicLength = sizeof(kMagic) - 1;

// The record ops of format 2.0 (http://wiki.ros.org/Bags/Format/2.0).
enum Op : std::uint8_t { kMessage = 2, kBagHeader = 3, kIndex = 4, kChunk = 5, kChunkInfo = 6, kConnection = 7 };

class BagBytes {
public:
  explicit BagBytes(const fs::path& file) : file_(file), in_(file, std::ios::binary) {
    if (!in_) throw FileError(file, 0, "", "cannot be read");
    size_ = fs::file_size(file);
  }
  std::uint64_t size() const { return size_; }
  std::string read(std::uint64_t offset, std::uint64_t length) {
    std::string bytes(length, '\0');
    in_.seekg(static_cast<std::streamoff>(offset));
    in_.read(bytes.data(), static_cast<std::streamsize>(length));
    if (!in_) fail(offset, "ends inside a record");
    return bytes;
  }
  [[noreturn]] void fail(std::uint64_t offset, const std::string& reason) const {
    throw FileError(file_, 0, "", "is not a readable ROS1 bag (at byte " + std::to_string(offset) + ": " + reason + ")");
  }

private:
  fs::path file_;
  std::ifstream in_;
  std::uint64_t size_ = 0;
};

std::uint32_t le32(const std::string& bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(bytes[at + static_cast<std::size_t>(i)]);
  return v;
}

// A record header's fields: name=value, each after its 4-byte length.
std::map<std::string, std::string> header_fields(const std::string& header, std::uint64_t offset, BagBytes& bag) {
  std::map<std::string, std::string> fields;
  for (std::size_t at = 0; at < header.size();) {
    if (header.size() - at < 4) bag.fail(offset, "a header field's length is cut off");
    const std::uint32_t length = le32(header, at);
    at += 4;
    if (length > header.size() - at) bag.fail(offset, "a header field runs past its header");
    const std::string field = header.substr(at, length);
    const std::size_t equals = field.find('=');
    if (equals == std::string::npos) bag.fail(offset, "a header field has no '='");
    fields[field.substr(0, equals)] = field.substr(equals + 1);
    at += length;
  }
  return fields;
}

std::uint32_t field_u32(const std::map<std::string, std::string>& fields, const char* name, std::uint64_t offset, BagBytes& bag) {
  const auto it = fields.find(name);
  if (it == fields.end() || it->second.size() != 4) bag.fail(offset, std::string("the field '") + name + "' is not 4 bytes");
  return le32(it->second, 0);
}

struct Record {
  std::map<std::string, std::string> fields;
  std::uint8_t op = 0;
  std::uint64_t data_offset = 0, data_length = 0, end = 0;
};

// The record at offset, which must end by limit.
Record record_at(std::uint64_t offset, std::uint64_t limit, BagBytes& bag) {
  if (limit - offset < 4) bag.fail(offset, "a record's header length is cut off");
  const std::uint32_t header_length = le32(bag.read(offset, 4), 0);
  if (header_length > limit - offset - 4) bag.fail(offset, "the record's header runs past its end");
  Record r;
  r.fields = header_fields(bag.read(offset + 4, header_length), offset, bag);
  const auto op = r.fields.find("op");
  if (op == r.fields.end() || op->second.size() != 1) bag.fail(offset, "the record has no one-byte op");
  r.op = static_cast<std::uint8_t>(op->second[0]);
  const std::uint64_t data_length_at = offset + 4 + header_length;
  if (limit - data_length_at < 4) bag.fail(offset, "a record's data length is cut off");
  r.data_length = le32(bag.read(data_length_at, 4), 0);
  r.data_offset = data_length_at + 4;
  if (r.data_length > limit - r.data_offset) bag.fail(offset, "the record's data runs past its end");
  r.end = r.data_offset + r.data_length;
  return r;
}

// A connection record's data is a header too (topic, type, md5sum, message_definition), which
// rosbag_storage parses without checking a field's length against the data.
void check_connection_data(const Record& r, std::uint64_t offset, BagBytes& bag) {
  if (r.op == kConnection) header_fields(bag.read(r.data_offset, r.data_length), offset, bag);
}

// What rosbag_storage reads by the counts of an index or a chunk's info.
void check_counts(const Record& r, std::uint64_t offset, BagBytes& bag) {
  if (r.op == kIndex && static_cast<std::uint64_t>(field_u32(r.fields, "count", offset, bag)) * 12 != r.data_length) {
    bag.fail(offset, "an index's count does not match its data");
  }
  if (r.op == kChunkInfo && static_cast<std::uint64_t>(field_u32(r.fields, "count", offset, bag)) * 8 != r.data_length) {
    bag.fail(offset, "a chunk's info count does not match its data");
  }
}

// Where a chunk's messages start, relative to its data: the index records after it point there, and
// rosbag_storage parses a message's header at an index's offset without checking it.
struct ChunkMessages {
  bool walked = false;  // an uncompressed chunk, whose records were walked
  std::uint32_t size = 0;
  std::vector<std::uint64_t> starts;  // ascending
};

ChunkMessages check_chunk(const Record& chunk, std::uint64_t offset, BagBytes& bag) {
  const auto compression = chunk.fields.find("compression");
  if (compression == chunk.fields.end()) bag.fail(offset, "a chunk names no compression");
  ChunkMessages messages;
  messages.size = field_u32(chunk.fields, "size", offset, bag);
  if (messages.size > kMaxChunkBytes) bag.fail(offset, "a chunk claims " + std::to_string(messages.size) + " bytes uncompressed");
  if (compression->second != "none") return messages;  // rosbag's decompressors check their own streams
  if (messages.size != chunk.data_length) bag.fail(offset, "an uncompressed chunk's size is not its data's");
  messages.walked = true;
  for (std::uint64_t at = chunk.data_offset; at < chunk.end;) {
    const Record inner = record_at(at, chunk.end, bag);
    if (inner.op != kMessage && inner.op != kConnection) bag.fail(at, "a chunk holds a record that is no message or connection");
    check_connection_data(inner, at, bag);
    if (inner.op == kMessage) messages.starts.push_back(at - chunk.data_offset);
    at = inner.end;
  }
  return messages;
}

// Each entry of an index (time, then the offset in the chunk before it) must point at one of that
// chunk's messages; in a compressed chunk, whose records are not walked, at least inside it.
void check_index_offsets(const Record& index, std::uint64_t offset, const std::optional<ChunkMessages>& chunk, BagBytes& bag) {
  if (!chunk) bag.fail(offset, "an index comes before any chunk");
  const std::string entries = bag.read(index.data_offset, index.data_length);
  for (std::size_t at = 0; at + 12 <= entries.size(); at += 12) {
    const std::uint32_t in_chunk = le32(entries, at + 8);
    const bool points_at_message =
        chunk->walked ? std::binary_search(chunk->starts.begin(), chunk->starts.end(), in_chunk) : in_chunk < chunk->size;
    if (!points_at_message) bag.fail(offset, "an index entry points at no message of its chunk");
  }
}

}  // namespace

void check_bag_structure(const fs::path& file) {
  BagBytes bag(file);
  if (bag.size() < kMagicLength || bag.read(0, kMagicLength) != kMagic) {
    bag.fail(0, "it does not open with \"#ROSBAG V2.0\"");
  }
  std::optional<ChunkMessages> last_chunk;
  for (std::uint64_t at = kMagicLength; at < bag.size();) {
    const Record r = record_at(at, bag.size(), bag);
    if (r.op == kBagHeader) {
      const auto index = r.fields.find("index_pos");
      if (index == r.fields.end() || index->second.size() != 8) bag.fail(at, "the bag header has no 8-byte index_pos");
      std::uint64_t index_pos = 0;
      std::memcpy(&index_pos, index->second.data(), 8);  // little-endian, as this machine
      if (index_pos > bag.size()) bag.fail(at, "the index lies past the end of the file");
    }
    if (r.op == kChunk) last_chunk = check_chunk(r, at, bag);
    check_counts(r, at, bag);
    check_connection_data(r, at, bag);
    if (r.op == kIndex) check_index_offsets(r, at, last_chunk, bag);
    at = r.end;
  }
}

}  // namespace fovx::rosbag_io
