// The XDMF sidecar: well-formed XML with one Polyvertex grid per frame, each pointing at its H5MD file
// through HyperSlabs that drop the leading time axis.
#include "core/io/h5md.hpp"
#include "core/io/xdmf.hpp"
#include "tests/io/io_test_util.hpp"
#include "tests/io/mini_xml.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <cstdlib>
#include <set>
#include <sstream>

namespace sievelab {
namespace {

using test::parse_xml;
using test::TempDir;
using test::XmlElement;

std::vector<hsize_t> numbers(const std::string& text) {
  std::istringstream in(text);
  std::vector<hsize_t> values;
  for (hsize_t v; in >> v;) values.push_back(v);
  return values;
}

// The per-frame grids of a written series (pointers into `root`).
std::vector<const XmlElement*> grids(const XmlElement& root) {
  EXPECT_EQ(root.name, "Xdmf");
  EXPECT_EQ(root.at("Version"), "3.0");
  const XmlElement& series = root.only("Domain").only("Grid");
  EXPECT_EQ(series.at("GridType"), "Collection");
  EXPECT_EQ(series.at("CollectionType"), "Temporal");
  return series.all("Grid");
}

// Checks a HyperSlab DataItem selecting time 0 of <h5>:/particles/all/<element>/value for n particles.
void expect_slab(const XmlElement& slab, const std::string& h5, const std::string& element, long n, bool vector) {
  SCOPED_TRACE(element);
  const std::string count = std::to_string(n) + (vector ? " 3" : "");
  EXPECT_EQ(slab.at("ItemType"), "HyperSlab");
  EXPECT_EQ(slab.at("Dimensions"), count);
  ASSERT_EQ(slab.children.size(), 2u);
  const XmlElement& selection = slab.children[0];
  EXPECT_EQ(selection.at("Format"), "XML");
  EXPECT_EQ(selection.at("Dimensions"), vector ? "3 3" : "3 2");
  const std::vector<hsize_t> start_stride_count = numbers(selection.text);
  const std::vector<hsize_t> expected =
      vector ? std::vector<hsize_t>{0, 0, 0, 1, 1, 1, 1, hsize_t(n), 3}
             : std::vector<hsize_t>{0, 0, 1, 1, 1, hsize_t(n)};
  EXPECT_EQ(start_stride_count, expected);
  const XmlElement& data = slab.children[1];
  EXPECT_EQ(data.at("Format"), "HDF");
  EXPECT_EQ(data.at("Dimensions"), "1 " + count);
  EXPECT_EQ(data.text, h5 + ":/particles/all/" + element + "/value");
}

std::set<std::string> attribute_names(const XmlElement& grid) {
  std::set<std::string> names;
  for (const XmlElement* a : grid.all("Attribute")) names.insert(a->at("Name"));
  return names;
}

TEST(MiniXml, RejectsMalformedDocuments) {
  EXPECT_NO_THROW(parse_xml("<?xml version=\"1.0\"?>\n<!DOCTYPE a [ ]><a x='1'><b/>t &amp; u</a>\n"));
  for (const char* bad : {"<a><b></a></b>", "<a>", "<a x=1/>", "<a>1 < 2</a>", "<a/><b/>", "<a x=\"&foo;\"/>",
                          "<a x=\"1\" x=\"2\"/>"}) {
    EXPECT_THROW(parse_xml(bad), std::runtime_error) << bad;
  }
}

TEST(Xdmf, OneGridPerFrameWithTimeAndCount) {
  TempDir tmp;
  const std::vector<XdmfFrame> frames = {
      {"frame_000.h5", 3, 0.1 + 0.2}, {"frame_001.h5", 7, 1e-3 / 3.0}, {"frame_002.h5", 1, 12.5}};
  write_xdmf_series(tmp.path("series.xmf"), frames);
  const XmlElement root = parse_xml(test::read_text_file(tmp.path("series.xmf")));
  const std::vector<const XmlElement*> g = grids(root);
  ASSERT_EQ(g.size(), frames.size());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    SCOPED_TRACE(i);
    const XmlElement& grid = *g[i];
    EXPECT_EQ(grid.at("GridType"), "Uniform");
    EXPECT_EQ(std::strtod(grid.only("Time").at("Value").c_str(), nullptr), frames[i].time);
    const XmlElement& topology = grid.only("Topology");
    EXPECT_EQ(topology.at("TopologyType"), "Polyvertex");
    EXPECT_EQ(topology.at("NumberOfElements"), std::to_string(frames[i].n));
    EXPECT_EQ(grid.only("Geometry").at("GeometryType"), "XYZ");
    expect_slab(grid.only("Geometry").only("DataItem"), frames[i].h5_file, "position", frames[i].n, true);
    for (const XmlElement* attribute : grid.all("Attribute")) {
      const std::string& name = attribute->at("Name");
      const bool vector = name == "velocity" || name == "angular_velocity" || name == "force";
      EXPECT_EQ(attribute->at("AttributeType"), vector ? "Vector" : "Scalar");
      EXPECT_EQ(attribute->at("Center"), "Node");
      expect_slab(attribute->only("DataItem"), frames[i].h5_file, name, frames[i].n, vector);
    }
    EXPECT_EQ(attribute_names(grid), (std::set<std::string>{"velocity", "angular_velocity", "force", "radius", "id",
                                                             "class_id", "scene_id"}));
  }
}

TEST(Xdmf, EmptyFramesAreSkipped) {
  TempDir tmp;
  write_xdmf_series(tmp.path("s.xmf"), {{"a.h5", 2, 0.0}, {"b.h5", 0, 1.0}, {"c.h5", 4, 2.0}});
  const XmlElement root = parse_xml(test::read_text_file(tmp.path("s.xmf")));
  const std::vector<const XmlElement*> g = grids(root);
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[0]->only("Time").at("Value"), "0");
  EXPECT_EQ(g[1]->only("Time").at("Value"), "2");
}

TEST(Xdmf, OptionalVectorsFollowTheFlags) {
  TempDir tmp;
  XdmfFrame frame{"a.h5", 2, 0.0};
  frame.has_velocity = false;
  frame.has_force = false;
  write_xdmf_series(tmp.path("s.xmf"), {frame});
  const XmlElement root = parse_xml(test::read_text_file(tmp.path("s.xmf")));
  const std::vector<const XmlElement*> g = grids(root);
  ASSERT_EQ(g.size(), 1u);
  EXPECT_EQ(attribute_names(*g[0]),
            (std::set<std::string>{"angular_velocity", "radius", "id", "class_id", "scene_id"}));
}

TEST(Xdmf, FileNamesAreEscaped) {
  TempDir tmp;
  write_xdmf_series(tmp.path("s.xmf"), {{"run <1> & \"2\".h5", 2, 0.0}});
  const XmlElement root = parse_xml(test::read_text_file(tmp.path("s.xmf")));
  const std::vector<const XmlElement*> g = grids(root);
  ASSERT_EQ(g.size(), 1u);
  EXPECT_EQ(g[0]->only("Geometry").only("DataItem").children.at(1).text,
            "run <1> & \"2\".h5:/particles/all/position/value");
}

TEST(Xdmf, InvalidFramesAreRefusedAndNothingIsWritten) {
  for (const XdmfFrame& bad : {XdmfFrame{"a.h5", -1, 0.0}, XdmfFrame{"", 3, 0.0}, XdmfFrame{"c:a.h5", 3, 0.0}}) {
    TempDir tmp;
    EXPECT_THROW(write_xdmf_series(tmp.path("s.xmf"), {{"ok.h5", 1, 0.0}, bad}), std::invalid_argument);
    EXPECT_TRUE(tmp.entries().empty());
  }
}

TEST(Xdmf, WrittenAtomically) {
  TempDir tmp;
  test::write_text_file(tmp.path("s.xmf"), std::string(100000, 'x'));
  write_xdmf_series(tmp.path("s.xmf"), {{"a.h5", 2, 0.0}});
  EXPECT_EQ(tmp.entries(), std::vector<std::string>{"s.xmf"});
  EXPECT_NO_THROW(parse_xml(test::read_text_file(tmp.path("s.xmf"))));
  EXPECT_THROW(write_xdmf_series(tmp.path("missing/s.xmf"), {{"a.h5", 2, 0.0}}), std::runtime_error);
  EXPECT_EQ(tmp.entries(), std::vector<std::string>{"s.xmf"});
}

// Every HDF DataItem of the sidecar names a dataset that exists in the H5MD file with the declared shape
// and number type.
TEST(Xdmf, ReferencesMatchTheH5mdFiles) {
  TempDir tmp;
  ParticleFrame a = test::sample_frame(3);
  ParticleFrame b = test::sample_frame(5);
  b.velocity.clear();
  write_h5md_frame(tmp.path("a.h5"), a, H5mdMeta{});
  write_h5md_frame(tmp.path("b.h5"), b, H5mdMeta{});
  XdmfFrame fb{"b.h5", 5, b.time};
  fb.has_velocity = false;
  write_xdmf_series(tmp.path("s.xmf"), {{"a.h5", 3, a.time}, fb});

  int checked = 0;
  const XmlElement root = parse_xml(test::read_text_file(tmp.path("s.xmf")));
  for (const XmlElement* grid : grids(root)) {
    std::vector<const XmlElement*> slabs = {&grid->only("Geometry").only("DataItem")};
    for (const XmlElement* attribute : grid->all("Attribute")) slabs.push_back(&attribute->only("DataItem"));
    for (const XmlElement* slab : slabs) {
      const XmlElement& data = slab->children.at(1);
      SCOPED_TRACE(data.text);
      const std::size_t colon = data.text.find(':');
      ASSERT_NE(colon, std::string::npos);
      const hid_t file = H5Fopen(tmp.path(data.text.substr(0, colon)).c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
      ASSERT_GE(file, 0);
      const hid_t dset = H5Dopen2(file, data.text.substr(colon + 1).c_str(), H5P_DEFAULT);
      ASSERT_GE(dset, 0);
      const hid_t space = H5Dget_space(dset);
      std::vector<hsize_t> dims(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)));
      H5Sget_simple_extent_dims(space, dims.data(), nullptr);
      EXPECT_EQ(dims, numbers(data.at("Dimensions")));
      const hid_t type = H5Dget_type(dset);
      EXPECT_EQ(H5Tget_class(type) == H5T_FLOAT ? "Float" : "Int", data.at("NumberType"));
      EXPECT_EQ(std::to_string(H5Tget_size(type)), data.at("Precision"));
      H5Tclose(type);
      H5Sclose(space);
      H5Dclose(dset);
      H5Fclose(file);
      ++checked;
    }
  }
  EXPECT_EQ(checked, 2 * (1 + 4) + 3 + 2);  // geometry and 4 scalars per grid, plus the vectors each file stores
}

}  // namespace
}  // namespace sievelab
