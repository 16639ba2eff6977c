#include "core/io/archive.hpp"

#include <cstring>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"

namespace sievelab {

namespace {
constexpr char kMagic[8] = {'S', 'V', 'L', 'A', 'R', 'C', 'H', '1'};

template <class T>
void append_pod(std::string& out, const T& v) {
  out.append(reinterpret_cast<const char*>(&v), sizeof(T));
}
}  // namespace

void ArchiveWriter::record(const std::string& name, char type, const std::vector<std::uint64_t>& shape,
                           const void* data, std::size_t bytes) {
  append_pod(body_, static_cast<std::uint64_t>(name.size()));
  body_.append(name);
  body_.push_back(type);
  append_pod(body_, static_cast<std::uint64_t>(shape.size()));
  for (auto d : shape) append_pod(body_, d);
  append_pod(body_, static_cast<std::uint64_t>(bytes));
  body_.append(static_cast<const char*>(data), bytes);
  ++count_;
}

void ArchiveWriter::put(const std::string& name, const std::vector<double>& v, std::vector<std::uint64_t> shape) {
  if (shape.empty()) shape = {v.size()};
  record(name, 'd', shape, v.data(), v.size() * sizeof(double));
}
void ArchiveWriter::put(const std::string& name, const std::vector<std::int32_t>& v, std::vector<std::uint64_t> shape) {
  if (shape.empty()) shape = {v.size()};
  record(name, 'i', shape, v.data(), v.size() * sizeof(std::int32_t));
}
void ArchiveWriter::put(const std::string& name, const std::vector<std::int64_t>& v, std::vector<std::uint64_t> shape) {
  if (shape.empty()) shape = {v.size()};
  record(name, 'l', shape, v.data(), v.size() * sizeof(std::int64_t));
}
void ArchiveWriter::put_string(const std::string& name, const std::string& s) {
  record(name, 's', {s.size()}, s.data(), s.size());
}

std::string ArchiveWriter::bytes() const {
  std::string out(kMagic, sizeof kMagic);
  append_pod(out, count_);
  out += body_;
  return out;
}

ArchiveReader::ArchiveReader(const std::string& bytes, const std::string& what) : what_(what) {
  std::size_t pos = 0;
  auto need = [&](std::size_t n) {
    if (pos + n > bytes.size()) throw InputError(what_ + ": truncated checkpoint archive");
  };
  auto read_u64 = [&]() {
    need(8);
    std::uint64_t v;
    std::memcpy(&v, bytes.data() + pos, 8);
    pos += 8;
    return v;
  };
  need(sizeof kMagic);
  if (std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) throw InputError(what_ + ": not a sievelab checkpoint archive");
  pos += sizeof kMagic;
  const std::uint64_t count = read_u64();
  for (std::uint64_t k = 0; k < count; ++k) {
    const std::uint64_t nlen = read_u64();
    need(nlen + 1);
    std::string name = bytes.substr(pos, nlen);
    pos += nlen;
    Record r;
    r.type = bytes[pos++];
    const std::uint64_t rank = read_u64();
    if (rank > 8) throw InputError(what_ + ": corrupt checkpoint archive (record '" + name + "')");
    for (std::uint64_t d = 0; d < rank; ++d) r.shape.push_back(read_u64());
    const std::uint64_t nbytes = read_u64();
    need(nbytes);
    r.data = bytes.substr(pos, nbytes);
    pos += nbytes;
    records_[name] = std::move(r);
  }
}

ArchiveReader ArchiveReader::from_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the checkpoint");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ArchiveReader(ss.str(), path);
}

const ArchiveReader::Record& ArchiveReader::get(const std::string& name, char type) const {
  const auto it = records_.find(name);
  if (it == records_.end()) throw InputError(what_ + ": the checkpoint has no '" + name + "'");
  if (it->second.type != type) throw InputError(what_ + ": '" + name + "' has the wrong type in the checkpoint");
  return it->second;
}

template <class T>
static std::vector<T> as_vector(const std::string& data) {
  std::vector<T> v(data.size() / sizeof(T));
  if (!v.empty()) std::memcpy(v.data(), data.data(), v.size() * sizeof(T));
  return v;
}

std::vector<double> ArchiveReader::doubles(const std::string& name) const { return as_vector<double>(get(name, 'd').data); }
std::vector<std::int32_t> ArchiveReader::int32s(const std::string& name) const {
  return as_vector<std::int32_t>(get(name, 'i').data);
}
std::vector<std::int64_t> ArchiveReader::int64s(const std::string& name) const {
  return as_vector<std::int64_t>(get(name, 'l').data);
}
std::string ArchiveReader::string(const std::string& name) const { return get(name, 's').data; }
double ArchiveReader::scalar_double(const std::string& name) const {
  const auto v = doubles(name);
  if (v.size() != 1) throw InputError(what_ + ": '" + name + "' is not a scalar");
  return v[0];
}
std::int64_t ArchiveReader::scalar_int(const std::string& name) const {
  const auto v = int64s(name);
  if (v.size() != 1) throw InputError(what_ + ": '" + name + "' is not a scalar");
  return v[0];
}
std::vector<std::uint64_t> ArchiveReader::shape(const std::string& name) const {
  const auto it = records_.find(name);
  if (it == records_.end()) throw InputError(what_ + ": the checkpoint has no '" + name + "'");
  return it->second.shape;
}

}  // namespace sievelab
