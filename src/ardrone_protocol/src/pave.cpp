#include "ardrone_protocol/pave.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

#include "ardrone_protocol/little_endian.h"

namespace ardrone_protocol
{
namespace
{
constexpr uint8_t kSignatureBytes[4] = {'P', 'a', 'V', 'E'};

// Position of the first "PaVE" at or after `from`, or `size` if there is none.
size_t findSignature(const uint8_t* data, size_t from, size_t size)
{
  if (size < 4)
  {
    return size;
  }
  for (size_t i = from; i + 4 <= size; ++i)
  {
    if (data[i] == 'P' && std::memcmp(data + i, kSignatureBytes, 4) == 0)
    {
      return i;
    }
  }
  return size;
}
}  // namespace

const char* toString(PaveError error)
{
  switch (error)
  {
    case PaveError::kGarbageBytes:
      return "garbage_bytes";
    case PaveError::kBadHeaderSize:
      return "bad_header_size";
    case PaveError::kOversizedPayload:
      return "oversized_payload";
    case PaveError::kBadDimensions:
      return "bad_dimensions";
    case PaveError::kCount:
      break;
  }
  return "unknown";
}

void PaveParser::Params::validate() const
{
  if (max_payload_bytes < 1024 || max_payload_bytes > (64u << 20))
  {
    throw std::invalid_argument("PaveParser: max_payload_bytes must be in [1024, 67108864], got " +
                                std::to_string(max_payload_bytes));
  }
  if (max_dimension_px < 16)
  {
    throw std::invalid_argument("PaveParser: max_dimension_px must be >= 16, got " + std::to_string(max_dimension_px));
  }
}

PaveParser::PaveParser() : PaveParser(Params{}) {}

PaveParser::PaveParser(const Params& params) : params_(params)
{
  params_.validate();
}

bool parsePaveHeader(const uint8_t* data, size_t size, PaveHeader& h)
{
  if (size < kPaveMinHeaderBytes || loadU32(data) != kPaveSignature)
  {
    return false;
  }
  h.version = data[4];
  h.video_codec = data[5];
  h.header_size = loadU16(data + 6);
  h.payload_size = loadU32(data + 8);
  h.encoded_width = loadU16(data + 12);
  h.encoded_height = loadU16(data + 14);
  h.display_width = loadU16(data + 16);
  h.display_height = loadU16(data + 18);
  h.frame_number = loadU32(data + 20);
  h.timestamp_ms = loadU32(data + 24);
  h.total_chunks = data[28];
  h.chunk_index = data[29];
  h.frame_type = data[30];
  h.control = data[31];
  h.stream_byte_position_lw = loadU32(data + 32);
  h.stream_byte_position_uw = loadU32(data + 36);
  h.stream_id = loadU16(data + 40);
  h.total_slices = data[42];
  h.slice_index = data[43];
  h.header1_size = data[44];
  h.header2_size = data[45];
  std::copy(data + 46, data + 48, h.reserved2.begin());
  h.advertised_size = loadU32(data + 48);
  std::copy(data + 52, data + 64, h.reserved3.begin());
  h.extra.clear();
  if (h.header_size > kPaveMinHeaderBytes && size >= h.header_size)
  {
    h.extra.assign(data + kPaveMinHeaderBytes, data + h.header_size);
  }
  return true;
}

std::vector<uint8_t> encodePaveFrame(const PaveHeader& h, const uint8_t* payload, size_t payload_size)
{
  const size_t header_size = std::max<size_t>(h.header_size, kPaveMinHeaderBytes);
  std::vector<uint8_t> out(header_size + payload_size, 0);
  uint8_t* d = out.data();
  storeU32(d, kPaveSignature);
  d[4] = h.version;
  d[5] = h.video_codec;
  storeU16(d + 6, static_cast<uint16_t>(header_size));
  storeU32(d + 8, static_cast<uint32_t>(payload_size));
  storeU16(d + 12, h.encoded_width);
  storeU16(d + 14, h.encoded_height);
  storeU16(d + 16, h.display_width);
  storeU16(d + 18, h.display_height);
  storeU32(d + 20, h.frame_number);
  storeU32(d + 24, h.timestamp_ms);
  d[28] = h.total_chunks;
  d[29] = h.chunk_index;
  d[30] = h.frame_type;
  d[31] = h.control;
  storeU32(d + 32, h.stream_byte_position_lw);
  storeU32(d + 36, h.stream_byte_position_uw);
  storeU16(d + 40, h.stream_id);
  d[42] = h.total_slices;
  d[43] = h.slice_index;
  d[44] = h.header1_size;
  d[45] = h.header2_size;
  std::copy(h.reserved2.begin(), h.reserved2.end(), d + 46);
  storeU32(d + 48, h.advertised_size);
  std::copy(h.reserved3.begin(), h.reserved3.end(), d + 52);
  const size_t extra = std::min(h.extra.size(), header_size - kPaveMinHeaderBytes);
  std::copy(h.extra.begin(), h.extra.begin() + static_cast<std::ptrdiff_t>(extra), d + kPaveMinHeaderBytes);
  if (payload_size > 0)
  {
    std::memcpy(d + header_size, payload, payload_size);
  }
  return out;
}

void PaveParser::feed(const uint8_t* data, size_t size, double arrival_s)
{
  if (size == 0)
  {
    return;
  }
  buffer_.insert(buffer_.end(), data, data + size);
  last_arrival_s_ = arrival_s;
}

void PaveParser::reset()
{
  buffer_.clear();
  read_ = 0;
}

void PaveParser::compact()
{
  if (read_ == buffer_.size())
  {
    buffer_.clear();
    read_ = 0;
  }
  else if (read_ > 65536 && read_ * 2 > buffer_.size())
  {
    buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(read_));
    read_ = 0;
  }
}

bool PaveParser::next(PaveFrame& out)
{
  while (true)
  {
    const uint8_t* data = buffer_.data();
    const size_t size = buffer_.size();
    const size_t sig = findSignature(data, read_, size);
    if (sig == size)
    {
      // Keep the last 3 bytes: they may be the start of a signature split across feeds.
      const size_t keep = std::min<size_t>(3, size - read_);
      count(PaveError::kGarbageBytes, size - read_ - keep);
      read_ = size - keep;
      compact();
      return false;
    }
    if (sig > read_)
    {
      count(PaveError::kGarbageBytes, sig - read_);
      read_ = sig;
    }
    if (size - read_ < kPaveMinHeaderBytes)
    {
      compact();
      return false;
    }
    PaveHeader header;
    parsePaveHeader(data + read_, size - read_, header);
    if (header.header_size < kPaveMinHeaderBytes || header.header_size > kPaveMaxHeaderBytes)
    {
      count(PaveError::kBadHeaderSize);
      read_ += 1;
      continue;
    }
    if (header.payload_size > params_.max_payload_bytes)
    {
      count(PaveError::kOversizedPayload);
      read_ += 1;
      continue;
    }
    const uint16_t max_dim = params_.max_dimension_px;
    if (header.encoded_width > max_dim || header.encoded_height > max_dim || header.display_width > max_dim ||
        header.display_height > max_dim)
    {
      count(PaveError::kBadDimensions);
      read_ += 1;
      continue;
    }
    const size_t total = static_cast<size_t>(header.header_size) + header.payload_size;
    if (size - read_ < total)
    {
      compact();
      return false;
    }
    if (header.header_size > kPaveMinHeaderBytes)
    {
      header.extra.assign(data + read_ + kPaveMinHeaderBytes, data + read_ + header.header_size);
    }
    out.header = std::move(header);
    out.payload.assign(data + read_ + out.header.header_size, data + read_ + total);
    out.arrival_s = last_arrival_s_;
    read_ += total;
    ++frames_;
    compact();
    return true;
  }
}

}  // namespace ardrone_protocol
