#include "core/io/xdmf.hpp"

#include "core/io/atomic_write.hpp"

#include <array>
#include <charconv>
#include <stdexcept>

namespace sievelab {
namespace {

// One per-particle element of the H5MD files as an XDMF Attribute (or, for position, the Geometry).
struct Field {
  const char* element;  // name under /particles/all
  bool vector;          // value shape (1,N,3) rather than (1,N)
  const char* number_type;
  int precision;  // bytes
};

constexpr Field kPosition{"position", true, "Float", 8};
constexpr Field kVelocity{"velocity", true, "Float", 8};
constexpr Field kOmega{"angular_velocity", true, "Float", 8};
constexpr Field kForce{"force", true, "Float", 8};
constexpr std::array<Field, 4> kScalars{{
    {"radius", false, "Float", 8},
    {"id", false, "Int", 4},
    {"class_id", false, "Int", 4},
    {"scene_id", false, "Int", 4},
}};

std::string xml_escape(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

// The shortest decimal text that reads back as the same double, whatever the C locale.
std::string exact_number(double x) {
  std::array<char, 32> text{};
  const std::to_chars_result r = std::to_chars(text.data(), text.data() + text.size(), x);
  return std::string(text.data(), r.ptr);
}

// A DataItem selecting time index 0 of <h5_file>:/particles/all/<element>/value: the stored shape is (1,N,3)
// or (1,N), the result (N,3) or (N). ParaView's readers need this HyperSlab to drop the leading time axis.
void append_slab(std::string& out, const std::string& indent, const std::string& h5_file, const Field& field,
                 long n) {
  const std::string count = std::to_string(n) + (field.vector ? " 3" : "");
  const std::string start_stride_count = field.vector ? "0 0 0 1 1 1 1 " + count : "0 0 1 1 1 " + count;
  out += indent + "<DataItem ItemType=\"HyperSlab\" Type=\"HyperSlab\" Dimensions=\"" + count + "\">\n";
  out += indent + "  <DataItem Dimensions=\"3 " + (field.vector ? "3" : "2") + "\" Format=\"XML\">" +
         start_stride_count + "</DataItem>\n";
  out += indent + "  <DataItem Dimensions=\"1 " + count + "\" NumberType=\"" + field.number_type +
         "\" Precision=\"" + std::to_string(field.precision) + "\" Format=\"HDF\">" + xml_escape(h5_file) +
         ":/particles/all/" + field.element + "/value</DataItem>\n";
  out += indent + "</DataItem>\n";
}

void append_attribute(std::string& out, const XdmfFrame& frame, const Field& field) {
  out += "        <Attribute Name=\"" + std::string(field.element) + "\" AttributeType=\"" +
         (field.vector ? "Vector" : "Scalar") + "\" Center=\"Node\">\n";
  append_slab(out, "          ", frame.h5_file, field, frame.n);
  out += "        </Attribute>\n";
}

void append_grid(std::string& out, std::size_t index, const XdmfFrame& frame) {
  const std::string n = std::to_string(frame.n);
  out += "      <Grid Name=\"frame_" + std::to_string(index) + "\" GridType=\"Uniform\">\n";
  out += "        <Time Value=\"" + exact_number(frame.time) + "\"/>\n";
  out += "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" + n + "\" NodesPerElement=\"1\"/>\n";
  out += "        <Geometry GeometryType=\"XYZ\">\n";
  append_slab(out, "          ", frame.h5_file, kPosition, frame.n);
  out += "        </Geometry>\n";
  if (frame.has_velocity) append_attribute(out, frame, kVelocity);
  if (frame.has_omega) append_attribute(out, frame, kOmega);
  if (frame.has_force) append_attribute(out, frame, kForce);
  for (const Field& field : kScalars) append_attribute(out, frame, field);
  out += "      </Grid>\n";
}

void check_frame(std::size_t index, const XdmfFrame& frame) {
  const std::string which = "XDMF frame " + std::to_string(index) + ": ";
  if (frame.n < 0) throw std::invalid_argument(which + "negative particle count " + std::to_string(frame.n));
  if (frame.h5_file.empty()) throw std::invalid_argument(which + "no H5MD file name");
  // XDMF splits "file:/dataset" at the first colon.
  if (frame.h5_file.find(':') != std::string::npos)
    throw std::invalid_argument(which + "H5MD file name '" + frame.h5_file + "' contains ':'");
}

}  // namespace

void write_xdmf_series(const std::string& xmf_path, const std::vector<XdmfFrame>& frames) {
  for (std::size_t i = 0; i < frames.size(); ++i) check_frame(i, frames[i]);
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
      "<Xdmf Version=\"3.0\">\n"
      "  <Domain>\n"
      "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (std::size_t i = 0; i < frames.size(); ++i) {
    // Frames without particles are skipped: ParaView's XDMF readers fail on zero-sized DataItems.
    if (frames[i].n > 0) append_grid(out, i, frames[i]);
  }
  out +=
      "    </Grid>\n"
      "  </Domain>\n"
      "</Xdmf>\n";
  write_file_atomic(xmf_path, out);
}

}  // namespace sievelab
