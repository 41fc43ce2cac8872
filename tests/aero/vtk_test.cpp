// VTK output: the files parse back to the mesh's counts and fields, and are written atomically.
#include <gtest/gtest.h>

#include <aero/aero.hpp>
#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

aero::Mesh SmallMesh() {
  aero::Configuration c;
  c.body.diameter = 0.1;
  c.body.nose.shape = aero::NoseShape::kCone;
  c.body.nose.length = 0.3;
  aero::SectionSpec cyl;
  cyl.length = 0.5;
  c.body.sections = {cyl};
  aero::FinSetSpec f;
  f.name = "tail";
  f.count = 3;
  f.root_chord = 0.08;
  f.tip_chord = 0.0;  // delta fins: triangles at the tip
  f.span = 0.06;
  f.leading_edge_x = 0.7;
  f.sweep_le = 0.6;
  c.fins = {f};
  aero::MeshOptions o;
  o.body_rings = 12;
  o.panels_per_ring = 12;
  o.fin_strips = 3;
  o.fin_chordwise = 4;
  o.base_rings = 2;
  return aero::MakeMesh(c, o);
}

fs::path TempDir(const std::string& name) {
  const fs::path d = fs::path(AEROCOUPLE_TEST_TMPDIR) / ("vtk_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string Slurp(const fs::path& p) {
  std::ifstream is(p, std::ios::binary);
  std::stringstream ss;
  ss << is.rdbuf();
  return ss.str();
}

std::vector<aero::PanelField> Fields(const aero::Mesh& m) {
  aero::PanelField cp{"Cp", 1, {}}, v{"surface velocity", 3, {}};
  for (std::size_t i = 0; i < m.size(); ++i) {
    cp.values.push_back(0.01 * static_cast<double>(i));
    for (int k = 0; k < 3; ++k) v.values.push_back(m.panels[i].centroid[k]);
  }
  return {cp, v};
}

int CountTriangles(const aero::Mesh& m) {
  int n = 0;
  for (const auto& p : m.panels) n += p.corners[3] == p.corners[2];
  return n;
}

TEST(WriteVtk, XmlFileParsesBackToTheMeshCountsAndFields) {
  const aero::Mesh m = SmallMesh();
  const int tri = CountTriangles(m);
  ASSERT_GT(tri, 0);
  const fs::path dir = TempDir("xml");
  const fs::path file = dir / "surface.vtu";
  aero::WriteVtk(m, Fields(m), file);
  const std::string s = Slurp(file);
  std::smatch mt;
  ASSERT_TRUE(
      std::regex_search(s, mt, std::regex("NumberOfPoints=\"(\\d+)\" NumberOfCells=\"(\\d+)\"")));
  const std::size_t npts = 4 * m.size() - tri;
  EXPECT_EQ(std::stoul(mt[1]), npts);
  EXPECT_EQ(std::stoul(mt[2]), m.size());
  for (const char* name :
       {"component", "ring", "index", "normal", "area", "Cp", "surface_velocity"})
    EXPECT_NE(s.find("Name=\"" + std::string(name) + "\""), std::string::npos) << name;
  // The types array: one entry per cell, 5 (triangle) or 9 (quad).
  const auto a = s.find("Name=\"types\" format=\"ascii\">");
  ASSERT_NE(a, std::string::npos);
  std::istringstream types(
      s.substr(s.find('>', a) + 1, s.find("</DataArray>", a) - s.find('>', a) - 1));
  int n5 = 0, n9 = 0, t = 0;
  while (types >> t) (t == 5 ? n5 : n9)++;
  EXPECT_EQ(n5, tri);
  EXPECT_EQ(n9, static_cast<int>(m.size()) - tri);
  EXPECT_EQ(s.substr(s.size() - 11), "</VTKFile>\n");
  // Atomic: only the target is left in the directory.
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    ++entries;
    EXPECT_EQ(e.path().filename(), "surface.vtu");
  }
  EXPECT_EQ(entries, 1);
}

TEST(WriteVtk, LegacyFileParsesBackToTheMeshCounts) {
  const aero::Mesh m = SmallMesh();
  const int tri = CountTriangles(m);
  const fs::path dir = TempDir("legacy");
  const fs::path file = dir / "surface.vtk";
  aero::WriteVtk(m, Fields(m), file);
  std::ifstream is(file);
  std::string line;
  std::getline(is, line);
  EXPECT_EQ(line, "# vtk DataFile Version 3.0");
  std::size_t points = 0, cells = 0, cell_size = 0, types = 0, cell_data = 0;
  int scalars = 0, normals = 0, field_arrays = 0;
  std::string word;
  while (is >> word) {
    if (word == "POINTS") is >> points;
    if (word == "CELLS") is >> cells >> cell_size;
    if (word == "CELL_TYPES") is >> types;
    if (word == "CELL_DATA") is >> cell_data;
    if (word == "SCALARS") ++scalars;
    if (word == "NORMALS") ++normals;
    if (word == "FieldData") is >> field_arrays;
  }
  EXPECT_EQ(points, 4 * m.size() - tri);
  EXPECT_EQ(cells, m.size());
  EXPECT_EQ(cell_size, points + m.size());
  EXPECT_EQ(types, m.size());
  EXPECT_EQ(cell_data, m.size());
  EXPECT_EQ(scalars, 1);       // component (the active scalar)
  EXPECT_EQ(normals, 1);       // normal
  EXPECT_EQ(field_arrays, 5);  // ring, index, area, Cp, surface_velocity
  for (const char* name : {"ring 1 ", "index 1 ", "area 1 ", "Cp 1 ", "surface_velocity 3 "})
    EXPECT_NE(Slurp(file).find(std::string("\n") + name + std::to_string(m.size())),
              std::string::npos)
        << name;
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    ++entries;
    EXPECT_EQ(e.path().filename(), "surface.vtk");
  }
  EXPECT_EQ(entries, 1);
}

TEST(WriteVtk, RejectsFieldsOfTheWrongSizeAndUnknownExtensions) {
  const aero::Mesh m = SmallMesh();
  const fs::path dir = TempDir("bad");
  auto fields = Fields(m);
  fields[1].values.pop_back();
  try {
    aero::WriteVtk(m, fields, dir / "x.vtu");
    ADD_FAILURE();
  } catch (const aero::InvalidArgument& e) {
    EXPECT_EQ(e.field(), "fields[1].values");
  }
  try {
    aero::WriteVtk(m, {}, dir / "x.stl");
    ADD_FAILURE();
  } catch (const aero::InvalidArgument& e) {
    EXPECT_EQ(e.field(), "path");
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(WriteVtk, RefusesARepeatedArrayName) {
  const aero::Mesh m = SmallMesh();
  const fs::path dir = TempDir("repeated");
  for (const std::string name : {"area", "Cp"}) {  // a built-in array, an earlier field
    auto fields = Fields(m);
    fields.push_back({name, 1, std::vector<double>(m.size(), 1.0)});
    try {
      aero::WriteVtk(m, fields, dir / "x.vtu");
      ADD_FAILURE() << name;
    } catch (const aero::InvalidArgument& e) {
      EXPECT_EQ(e.field(), "fields[2].name") << name;
    }
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(WriteVtk, RefusesNonFiniteValuesNamingTheFieldAndCell) {
  const aero::Mesh m = SmallMesh();
  const fs::path dir = TempDir("nonfinite");
  for (const double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    for (std::size_t f = 0; f < 2; ++f) {
      auto fields = Fields(m);
      const std::size_t cell = 2, comp = fields[f].components == 3 ? 1 : 0;
      fields[f].values[cell * static_cast<std::size_t>(fields[f].components) + comp] = bad;
      try {
        aero::WriteVtk(m, fields, dir / "x.vtu");
        ADD_FAILURE() << "non-finite value written";
      } catch (const aero::InvalidArgument& e) {
        const std::string what = e.what();
        EXPECT_EQ(e.field().rfind("fields[" + std::to_string(f) + "].values[", 0), 0u) << what;
        EXPECT_NE(what.find("\"" + fields[f].name + "\""), std::string::npos) << what;
        EXPECT_NE(what.find("cell 2"), std::string::npos) << what;
      }
    }
  }
  EXPECT_TRUE(fs::is_empty(dir));  // nothing written, not even a temporary
}

TEST(WriteVtk, FailsCleanlyWhenTheDirectoryDoesNotExist) {
  const fs::path dir = TempDir("missing");
  EXPECT_THROW(aero::WriteVtk(SmallMesh(), {}, dir / "no" / "such" / "surface.vtu"),
               std::runtime_error);
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(WriteVtk, OverwritesAnExistingFileAsAWhole) {
  const aero::Mesh m = SmallMesh();
  const fs::path dir = TempDir("overwrite");
  { std::ofstream(dir / "surface.vtu") << "old contents that are longer than nothing\n"; }
  aero::WriteVtk(m, {}, dir / "surface.vtu");
  const std::string s = Slurp(dir / "surface.vtu");
  EXPECT_EQ(s.rfind("<?xml", 0), 0u);
  EXPECT_EQ(s.find("old contents"), std::string::npos);
}

// ---- binary (appended) files and component names, parsed back independently of the writer ----

struct ParsedArray {
  std::string type;
  int components = 1;
  std::vector<double> values;  // integers are exact in a double at these sizes
};

// The arrays of an XML file by name ("Points" for the point coordinates), read from the inline
// ASCII text or from the raw appended block, whichever the file uses.
std::map<std::string, ParsedArray> ParseVtu(const std::string& s) {
  std::map<std::string, ParsedArray> out;
  const std::regex tag(
      "<DataArray type=\"(\\w+)\"(?: Name=\"([^\"]*)\")?(?: NumberOfComponents=\"(\\d+)\")? "
      "format=\"(ascii|appended)\"(?: offset=\"(\\d+)\"/)?>");
  const auto raw = s.find("<AppendedData encoding=\"raw\">");
  const std::size_t base = raw == std::string::npos ? 0 : s.find('_', raw) + 1;
  auto byte = [&](std::size_t at) {
    return static_cast<std::uint64_t>(static_cast<unsigned char>(s.at(at)));
  };
  auto le = [&](std::size_t at, int width) {
    std::uint64_t v = 0;
    for (int b = 0; b < width; ++b) v |= byte(at + static_cast<std::size_t>(b)) << (8 * b);
    return v;
  };
  std::uint64_t expected_offset = 0;
  for (auto it = std::sregex_iterator(
           s.begin(),
           s.begin() + static_cast<std::ptrdiff_t>(raw == std::string::npos ? s.size() : raw), tag);
       it != std::sregex_iterator(); ++it) {
    const std::smatch& m = *it;
    ParsedArray a;
    a.type = m[1];
    a.components = m[3].matched ? std::stoi(m[3]) : 1;
    const std::string name = m[2].matched ? std::string(m[2]) : "Points";
    if (m[4] == "ascii") {
      const auto begin = static_cast<std::size_t>(m.position(0) + m.length(0));
      std::istringstream is(s.substr(begin, s.find("</DataArray>", begin) - begin));
      std::string word;
      while (is >> word) a.values.push_back(std::stod(word));
    } else {
      const std::uint64_t offset = std::stoull(m[5]);
      EXPECT_EQ(offset, expected_offset) << name << ": the blocks follow each other";
      const std::uint64_t bytes = le(base + offset, 8);
      const int width = a.type == "Float64" || a.type == "Int64" ? 8 : a.type == "Int32" ? 4 : 1;
      EXPECT_EQ(bytes % static_cast<std::uint64_t>(width), 0u) << name;
      for (std::uint64_t i = 0; i < bytes / static_cast<std::uint64_t>(width); ++i) {
        const std::uint64_t v =
            le(base + offset + 8 + i * static_cast<std::uint64_t>(width), width);
        if (a.type == "Float64")
          a.values.push_back(std::bit_cast<double>(v));
        else if (a.type == "Int64")
          a.values.push_back(static_cast<double>(static_cast<std::int64_t>(v)));
        else if (a.type == "Int32")
          a.values.push_back(
              static_cast<double>(static_cast<std::int32_t>(static_cast<std::uint32_t>(v))));
        else
          a.values.push_back(static_cast<double>(v));
      }
      expected_offset = offset + 8 + bytes;
    }
    out[name] = a;
  }
  if (raw != std::string::npos) {
    // The last block ends where the element does: no byte unaccounted for, none missing.
    EXPECT_EQ(s.compare(base + expected_offset, 18, "\n  </AppendedData>"), 0);
  }
  return out;
}

// The FieldData string array as VTK writes it in ASCII: byte values, each string ended by 0.
std::vector<std::string> ComponentNames(const std::string& s) {
  std::smatch m;
  const std::regex tag(
      "<FieldData>\\s*<Array type=\"String\" Name=\"component_names\" NumberOfTuples=\"(\\d+)\" "
      "format=\"ascii\">([^<]*)</Array>\\s*</FieldData>");
  if (!std::regex_search(s, m, tag)) return {};
  std::vector<std::string> names(1);
  std::istringstream is(m[2]);
  int code = 0;
  while (is >> code) {
    if (code == 0)
      names.emplace_back();
    else
      names.back().push_back(static_cast<char>(code));
  }
  names.pop_back();  // the empty string after the last terminator
  EXPECT_EQ(names.size(), std::stoul(m[1]));
  return names;
}

TEST(WriteVtk, BinaryAppendedFileHoldsExactlyTheAsciiFilesValues) {
  const aero::Mesh m = SmallMesh();
  const fs::path dir = TempDir("binary");
  aero::WriteVtk(m, Fields(m), dir / "ascii.vtu");
  aero::WriteVtk(m, Fields(m), dir / "binary.vtu",
                 {.encoding = aero::VtkEncoding::kBinaryAppended});
  const std::string a = Slurp(dir / "ascii.vtu"), b = Slurp(dir / "binary.vtu");
  EXPECT_NE(b.find("header_type=\"UInt64\""), std::string::npos);
  EXPECT_NE(b.find("byte_order=\"LittleEndian\""), std::string::npos);
  EXPECT_NE(b.find("<AppendedData encoding=\"raw\">"), std::string::npos);
  EXPECT_EQ(b.find("format=\"ascii\"", b.find("<Piece")), std::string::npos)
      << "every array of the piece is in the appended block";
  EXPECT_EQ(b.substr(b.size() - 11), "</VTKFile>\n");
  EXPECT_LT(b.size(), a.size());
  const auto pa = ParseVtu(a), pb = ParseVtu(b);
  ASSERT_EQ(pa.size(), pb.size());
  for (const char* name : {"Points", "connectivity", "offsets", "types", "component", "ring",
                           "index", "normal", "area", "Cp", "surface_velocity"}) {
    ASSERT_TRUE(pa.count(name) && pb.count(name)) << name;
    EXPECT_EQ(pa.at(name).type, pb.at(name).type) << name;
    EXPECT_EQ(pa.at(name).components, pb.at(name).components) << name;
    EXPECT_FALSE(pb.at(name).values.empty()) << name;
    EXPECT_EQ(pa.at(name).values, pb.at(name).values) << name;  // bit for bit, not near
  }
  // And they are the mesh's: the first corner, the Cp field, the last offset.
  const std::size_t npts = 4 * m.size() - static_cast<std::size_t>(CountTriangles(m));
  ASSERT_EQ(pb.at("Points").values.size(), 3 * npts);
  for (int k = 0; k < 3; ++k)
    EXPECT_EQ(pb.at("Points").values[static_cast<std::size_t>(k)], m.panels[0].corners[0][k]);
  EXPECT_EQ(pb.at("Cp").values, Fields(m)[0].values);
  EXPECT_EQ(pb.at("offsets").values.back(), static_cast<double>(npts));
  EXPECT_EQ(pb.at("connectivity").values.size(), npts);
  // Atomic as the ASCII writer: nothing beside the two files.
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 2);
}

TEST(WriteVtk, BothEncodingsNameTheComponentsInFieldData) {
  const aero::Mesh m = SmallMesh();
  const fs::path dir = TempDir("names");
  std::vector<std::string> expected;
  for (const auto& c : m.components) expected.push_back(c.name);
  ASSERT_GE(expected.size(), 4u);  // body, base, tail[0..2]
  for (const auto enc : {aero::VtkEncoding::kAscii, aero::VtkEncoding::kBinaryAppended}) {
    aero::WriteVtk(m, {}, dir / "s.vtu", {.encoding = enc});
    const std::string s = Slurp(dir / "s.vtu");
    EXPECT_EQ(ComponentNames(s), expected);
    // The per-cell ids index that list.
    const auto cells = ParseVtu(s);
    for (double id : cells.at("component").values) {
      EXPECT_GE(id, 0.0);
      EXPECT_LT(id, static_cast<double>(expected.size()));
    }
  }
}

TEST(WriteVtk, BinaryIsRefusedForTheLegacyFormat) {
  const fs::path dir = TempDir("binary_legacy");
  try {
    aero::WriteVtk(SmallMesh(), {}, dir / "s.vtk",
                   {.encoding = aero::VtkEncoding::kBinaryAppended});
    ADD_FAILURE();
  } catch (const aero::InvalidArgument& e) {
    EXPECT_EQ(e.field(), "options.encoding");
  }
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(WritePvd, ListsTheFilesWithTheirTimestepsInOrder) {
  const fs::path dir = TempDir("pvd");
  aero::WritePvd({{0.8, "surface_0.80.vtu"}, {1.5, "surface_1.50.vtu"}, {2.0, "a&b.vtu"}},
                 dir / "surface.pvd");
  const std::string s = Slurp(dir / "surface.pvd");
  EXPECT_EQ(s.rfind("<?xml", 0), 0u);
  EXPECT_NE(s.find("<VTKFile type=\"Collection\""), std::string::npos);
  const std::regex ds("<DataSet timestep=\"([^\"]*)\" group=\"\" part=\"0\" file=\"([^\"]*)\"/>");
  std::vector<std::string> steps, files;
  for (auto it = std::sregex_iterator(s.begin(), s.end(), ds); it != std::sregex_iterator(); ++it) {
    steps.push_back((*it)[1]);
    files.push_back((*it)[2]);
  }
  EXPECT_EQ(steps, (std::vector<std::string>{"0.8", "1.5", "2"}));
  EXPECT_EQ(files,
            (std::vector<std::string>{"surface_0.80.vtu", "surface_1.50.vtu", "a&amp;b.vtu"}));
  EXPECT_EQ(s.substr(s.size() - 11), "</VTKFile>\n");
}

TEST(WritePvd, RefusesRepeatedOrNonFiniteTimestepsAndOtherExtensions) {
  const fs::path dir = TempDir("pvd_bad");
  const auto field_of = [&](const std::vector<aero::PvdEntry>& e, const fs::path& p) {
    try {
      aero::WritePvd(e, p);
    } catch (const aero::InvalidArgument& x) {
      return x.field();
    }
    return std::string("(written)");
  };
  EXPECT_EQ(field_of({{1.0, "a.vtu"}, {1.0, "b.vtu"}}, dir / "s.pvd"), "entries[1].timestep");
  EXPECT_EQ(field_of({{std::numeric_limits<double>::quiet_NaN(), "a.vtu"}}, dir / "s.pvd"),
            "entries[0].timestep");
  EXPECT_EQ(field_of({{1.0, "a.vtu"}}, dir / "s.xml"), "path");
  EXPECT_TRUE(fs::is_empty(dir));
}

}  // namespace
