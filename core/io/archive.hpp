#pragma once
// A small self-describing binary archive for checkpoints: named arrays of doubles, 64-bit and 32-bit
// integers with their shape, plus named strings. Values are stored bit for bit (a restart must continue a
// run exactly), little-endian as on every machine sievelab runs on.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace sievelab {

class ArchiveWriter {
 public:
  void put(const std::string& name, const std::vector<double>& v, std::vector<std::uint64_t> shape = {});
  void put(const std::string& name, const std::vector<std::int32_t>& v, std::vector<std::uint64_t> shape = {});
  void put(const std::string& name, const std::vector<std::int64_t>& v, std::vector<std::uint64_t> shape = {});
  void put_string(const std::string& name, const std::string& s);
  void put_scalar(const std::string& name, double v) { put(name, std::vector<double>{v}); }
  void put_scalar(const std::string& name, std::int64_t v) { put(name, std::vector<std::int64_t>{v}); }
  // The archive as bytes (header, then the records in the order they were put).
  std::string bytes() const;

 private:
  std::string body_;
  std::uint64_t count_ = 0;
  void record(const std::string& name, char type, const std::vector<std::uint64_t>& shape, const void* data,
              std::size_t bytes);
};

class ArchiveReader {
 public:
  // Parses an archive; throws InputError naming `what` (the file) when it is not one or is truncated.
  ArchiveReader(const std::string& bytes, const std::string& what);
  static ArchiveReader from_file(const std::string& path);

  bool has(const std::string& name) const { return records_.count(name) > 0; }
  std::vector<double> doubles(const std::string& name) const;
  std::vector<std::int32_t> int32s(const std::string& name) const;
  std::vector<std::int64_t> int64s(const std::string& name) const;
  std::string string(const std::string& name) const;
  double scalar_double(const std::string& name) const;
  std::int64_t scalar_int(const std::string& name) const;
  std::vector<std::uint64_t> shape(const std::string& name) const;

 private:
  struct Record {
    char type = 0;
    std::vector<std::uint64_t> shape;
    std::string data;
  };
  const Record& get(const std::string& name, char type) const;
  std::map<std::string, Record> records_;
  std::string what_;
};

}  // namespace sievelab
