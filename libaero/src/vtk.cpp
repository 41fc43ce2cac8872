// VTK surface output (ParaView): XML UnstructuredGrid (.vtu, ASCII or raw appended binary) or
// legacy ASCII (.vtk), and .pvd collections. Each panel is one cell (VTK_QUAD = 9, or
// VTK_TRIANGLE = 5 when c[3] == c[2]) with its own corner points (no point merging, so per-cell
// data stays per cell). Written to a temporary file beside the target and renamed over it (atomic
// on POSIX file systems).
#include "aero/vtk.hpp"

#include <bit>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <functional>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>

#include "geometry_internal.hpp"

namespace aero {
namespace {

bool IsTriangle(const Panel& p) { return p.corners[3] == p.corners[2]; }

/// A field name safe for both formats (no blanks; XML-escaped characters removed).
std::string CleanName(const std::string& name) {
  std::string s;
  for (char c : name)
    s += (c == ' ' || c == '\t' || c == '"' || c == '<' || c == '>' || c == '&') ? '_' : c;
  return s.empty() ? "field" : s;
}

struct Cell {
  std::string name;
  int components;
  bool integer;
  std::vector<double> values;
};

std::vector<Cell> CellArrays(const Mesh& mesh, const std::vector<PanelField>& fields) {
  const std::size_t n = mesh.panels.size();
  std::vector<Cell> out;
  Cell comp{"component", 1, true, {}}, ring{"ring", 1, true, {}}, index{"index", 1, true, {}};
  Cell normal{"normal", 3, false, {}}, area{"area", 1, false, {}};
  for (const Panel& p : mesh.panels) {
    comp.values.push_back(p.component);
    ring.values.push_back(p.ring);
    index.values.push_back(p.index);
    for (int k = 0; k < 3; ++k) normal.values.push_back(p.normal[k]);
    area.values.push_back(p.area);
  }
  out = {comp, ring, index, normal, area};
  for (std::size_t f = 0; f < fields.size(); ++f) {
    const PanelField& pf = fields[f];
    const std::string fname = "fields[" + std::to_string(f) + "]";
    if (pf.components != 1 && pf.components != 3)
      detail::Fail(fname + ".components", pf.components, "must be 1 (scalar) or 3 (vector)");
    if (pf.values.size() != n * static_cast<std::size_t>(pf.components))
      detail::Fail(fname + ".values", static_cast<int>(pf.values.size()),
                   "size must be panels x components = " + std::to_string(n * pf.components) +
                       " (field \"" + pf.name + "\")");
    // NaN / inf would be written as text ParaView cannot read ("nan"), or silently shown as data.
    for (std::size_t v = 0; v < pf.values.size(); ++v)
      if (!std::isfinite(pf.values[v])) {
        const std::size_t cell = v / static_cast<std::size_t>(pf.components);
        std::ostringstream os;
        os << pf.values[v];
        detail::Fail(
            fname + ".values[" + std::to_string(v) + "]", os.str(),
            "must be finite (field \"" + pf.name + "\", cell " + std::to_string(cell) +
                (pf.components == 3 ? ", component " + std::to_string(v % 3) : std::string()) +
                ")");
      }
    const std::string clean = CleanName(pf.name);
    // A repeated name makes the file ambiguous, and VTK 9.1's XML reader crashes on it.
    for (const Cell& c : out)
      if (c.name == clean)
        detail::Fail(fname + ".name", pf.name,
                     "is already an array of the file (component, ring, index, normal and area "
                     "are always written; blanks and quotes become '_')");
    out.push_back({clean, pf.components, false, pf.values});
  }
  return out;
}

void WriteValues(std::ostream& os, const Cell& c) {
  for (std::size_t i = 0; i < c.values.size(); ++i) {
    if (c.integer)
      os << static_cast<long long>(c.values[i]);
    else
      os << c.values[i];
    os << ((i + 1) % static_cast<std::size_t>(3 * c.components) == 0 ? '\n' : ' ');
  }
  os << '\n';
}

// The component names as VTK writes a string array in ASCII: each byte as a (signed) decimal
// number, each string ended by a 0. ParaView shows it in the information panel, so the integer
// "component" cell array can be read as a name.
void WriteComponentNames(std::ostream& os, const Mesh& mesh) {
  os << "    <FieldData>\n      <Array type=\"String\" Name=\"component_names\" NumberOfTuples=\""
     << mesh.components.size() << "\" format=\"ascii\">\n";
  for (const Component& c : mesh.components) {
    os << "       ";
    for (char ch : c.name) os << ' ' << static_cast<int>(static_cast<signed char>(ch));
    os << " 0\n";
  }
  os << "      </Array>\n    </FieldData>\n";
}

void WriteXml(std::ostream& os, const Mesh& mesh, const std::vector<Cell>& cells) {
  std::size_t npts = 0;
  for (const Panel& p : mesh.panels) npts += IsTriangle(p) ? 3 : 4;
  os << "<?xml version=\"1.0\"?>\n"
        "<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        "  <UnstructuredGrid>\n";
  WriteComponentNames(os, mesh);
  os << "    <Piece NumberOfPoints=\"" << npts << "\" NumberOfCells=\"" << mesh.panels.size()
     << "\">\n"
     << "      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" "
        "format=\"ascii\">\n";
  for (const Panel& p : mesh.panels)
    for (int k = 0; k < (IsTriangle(p) ? 3 : 4); ++k)
      os << p.corners[k].x() << ' ' << p.corners[k].y() << ' ' << p.corners[k].z() << '\n';
  os << "        </DataArray>\n      </Points>\n      <Cells>\n"
        "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  std::size_t next = 0;
  for (const Panel& p : mesh.panels) {
    const int k = IsTriangle(p) ? 3 : 4;
    for (int j = 0; j < k; ++j) os << next++ << (j + 1 < k ? ' ' : '\n');
  }
  os << "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" "
        "format=\"ascii\">\n";
  next = 0;
  for (const Panel& p : mesh.panels) os << (next += IsTriangle(p) ? 3 : 4) << '\n';
  os << "        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" "
        "format=\"ascii\">\n";
  for (const Panel& p : mesh.panels) os << (IsTriangle(p) ? 5 : 9) << '\n';
  os << "        </DataArray>\n      </Cells>\n      <CellData Scalars=\"component\" "
        "Normals=\"normal\">\n";
  for (const Cell& c : cells) {
    os << "        <DataArray type=\"" << (c.integer ? "Int32" : "Float64") << "\" Name=\""
       << c.name << "\" NumberOfComponents=\"" << c.components << "\" format=\"ascii\">\n";
    WriteValues(os, c);
    os << "        </DataArray>\n";
  }
  os << "      </CellData>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
}

// Raw appended data: every array is a UInt64 byte count followed by its values, little-endian
// whatever the host (bytes are composed explicitly, not copied from memory).
class Appended {
 public:
  std::uint64_t size() const { return bytes_.size(); }
  const std::string& bytes() const { return bytes_; }
  void Header(std::uint64_t count, std::size_t width) { Put(count * width, 8); }
  void Put(std::uint64_t v, int width) {
    for (int b = 0; b < width; ++b) bytes_.push_back(static_cast<char>((v >> (8 * b)) & 0xffu));
  }
  void PutDouble(double v) { Put(std::bit_cast<std::uint64_t>(v), 8); }

 private:
  std::string bytes_;
};

void WriteXmlBinary(std::ostream& os, const Mesh& mesh, const std::vector<Cell>& cells) {
  std::size_t npts = 0;
  for (const Panel& p : mesh.panels) npts += IsTriangle(p) ? 3 : 4;
  const std::size_t ncells = mesh.panels.size();
  Appended data;
  std::ostringstream xml;
  const auto array = [&](const char* type, const std::string& name, int components) {
    xml << "        <DataArray type=\"" << type << '"';
    if (!name.empty()) xml << " Name=\"" << name << '"';
    if (components > 1) xml << " NumberOfComponents=\"" << components << '"';
    xml << " format=\"appended\" offset=\"" << data.size() << "\"/>\n";
  };
  xml << "      <Points>\n";
  array("Float64", "", 3);
  data.Header(3 * npts, 8);
  for (const Panel& p : mesh.panels)
    for (int k = 0; k < (IsTriangle(p) ? 3 : 4); ++k)
      for (int d = 0; d < 3; ++d) data.PutDouble(p.corners[k][d]);
  xml << "      </Points>\n      <Cells>\n";
  array("Int64", "connectivity", 1);
  data.Header(npts, 8);
  for (std::uint64_t i = 0; i < npts; ++i) data.Put(i, 8);
  array("Int64", "offsets", 1);
  data.Header(ncells, 8);
  std::uint64_t next = 0;
  for (const Panel& p : mesh.panels) data.Put(next += IsTriangle(p) ? 3 : 4, 8);
  array("UInt8", "types", 1);
  data.Header(ncells, 1);
  for (const Panel& p : mesh.panels) data.Put(IsTriangle(p) ? 5 : 9, 1);
  xml << "      </Cells>\n      <CellData Scalars=\"component\" Normals=\"normal\">\n";
  for (const Cell& c : cells) {
    array(c.integer ? "Int32" : "Float64", c.name, c.components);
    data.Header(c.values.size(), c.integer ? 4 : 8);
    for (double v : c.values) {
      if (c.integer)
        data.Put(static_cast<std::uint32_t>(static_cast<std::int32_t>(v)), 4);
      else
        data.PutDouble(v);
    }
  }
  xml << "      </CellData>\n";
  // header_type needs file version 1.0; the ASCII files keep 0.1, which has no headers to size.
  os << "<?xml version=\"1.0\"?>\n"
        "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
        "header_type=\"UInt64\">\n"
        "  <UnstructuredGrid>\n";
  WriteComponentNames(os, mesh);
  os << "    <Piece NumberOfPoints=\"" << npts << "\" NumberOfCells=\"" << ncells << "\">\n"
     << xml.str() << "    </Piece>\n  </UnstructuredGrid>\n  <AppendedData encoding=\"raw\">\n   _";
  os.write(data.bytes().data(), static_cast<std::streamsize>(data.bytes().size()));
  os << "\n  </AppendedData>\n</VTKFile>\n";
}

void WriteLegacy(std::ostream& os, const Mesh& mesh, const std::vector<Cell>& cells) {
  std::size_t npts = 0;
  for (const Panel& p : mesh.panels) npts += IsTriangle(p) ? 3 : 4;
  os << "# vtk DataFile Version 3.0\nAeroCouple panel mesh (components:";
  for (const Component& c : mesh.components) os << ' ' << c.name;
  os << ")\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS " << npts << " double\n";
  for (const Panel& p : mesh.panels)
    for (int k = 0; k < (IsTriangle(p) ? 3 : 4); ++k)
      os << p.corners[k].x() << ' ' << p.corners[k].y() << ' ' << p.corners[k].z() << '\n';
  os << "CELLS " << mesh.panels.size() << ' ' << (npts + mesh.panels.size()) << '\n';
  std::size_t next = 0;
  for (const Panel& p : mesh.panels) {
    const int k = IsTriangle(p) ? 3 : 4;
    os << k;
    for (int j = 0; j < k; ++j) os << ' ' << next++;
    os << '\n';
  }
  os << "CELL_TYPES " << mesh.panels.size() << '\n';
  for (const Panel& p : mesh.panels) os << (IsTriangle(p) ? 5 : 9) << '\n';
  // The first scalar (component) and the normals as attributes; everything else as FIELD arrays,
  // which legacy readers load whole (a second SCALARS block is skipped by default).
  os << "CELL_DATA " << mesh.panels.size() << '\n';
  std::vector<const Cell*> rest;
  for (const Cell& c : cells) {
    if (c.name == "component") {
      os << "SCALARS component int 1\nLOOKUP_TABLE default\n";
      WriteValues(os, c);
    } else if (c.name == "normal") {
      os << "NORMALS normal double\n";
      WriteValues(os, c);
    } else {
      rest.push_back(&c);
    }
  }
  os << "FIELD FieldData " << rest.size() << '\n';
  for (const Cell* c : rest) {
    os << c->name << ' ' << c->components << ' ' << mesh.panels.size()
       << (c->integer ? " int\n" : " double\n");
    WriteValues(os, *c);
  }
}

// Writes through `body` into a temporary file beside `path`, then renames it over `path`.
void WriteAtomically(const std::filesystem::path& path,
                     const std::function<void(std::ostream&)>& body) {
  std::random_device rd;
  std::ostringstream suffix;
  suffix << ".tmp" << std::hex << rd() << rd();
  std::filesystem::path tmp = path;
  tmp += suffix.str();
  {
    // Binary mode: the appended data must reach the file byte for byte on every platform.
    std::ofstream os(tmp, std::ios::out | std::ios::trunc | std::ios::binary);
    if (!os)
      throw std::runtime_error("cannot open " + tmp.string() +
                               " for writing: " + std::strerror(errno));
    os.precision(17);
    errno = 0;
    body(os);
    os.flush();
    if (!os) {
      // The stream keeps no reason; errno still holds the failed write's (ENOSPC on a full disk,
      // EFBIG over a file-size limit), when the C library set one.
      const int err = errno;
      os.close();
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw std::runtime_error("cannot write " + path.string() + ": " +
                               (err != 0 ? std::strerror(err) : "the write failed") +
                               " (its temporary file is removed)");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::error_code ec2;
    std::filesystem::remove(tmp, ec2);
    throw std::runtime_error("cannot rename " + tmp.string() + " to " + path.string() + ": " +
                             ec.message());
  }
}

// The shortest text that reads back as the same double: a Mach number 0.8 is "0.8" on the time
// slider, not 0.80000000000000004.
std::string Shortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string XmlAttribute(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out.append("&amp;");
        break;
      case '<':
        out.append("&lt;");
        break;
      case '>':
        out.append("&gt;");
        break;
      case '"':
        out.append("&quot;");
        break;
      default:
        out.push_back(c);
    }
  }
  return out;
}

}  // namespace

void WriteVtk(const Mesh& mesh, const std::vector<PanelField>& fields,
              const std::filesystem::path& path, const VtkOptions& options) {
  const std::string ext = path.extension().string();
  if (ext != ".vtu" && ext != ".vtk")
    detail::Fail("path", path.string(), "the extension must be .vtu (XML) or .vtk (legacy)");
  const bool binary = options.encoding == VtkEncoding::kBinaryAppended;
  if (binary && ext == ".vtk")
    detail::Fail("options.encoding", std::string("binary"),
                 "needs the XML format (.vtu); the legacy .vtk writer is ASCII only");
  const std::vector<Cell> cells = CellArrays(mesh, fields);
  WriteAtomically(path, [&](std::ostream& os) {
    if (ext == ".vtk")
      WriteLegacy(os, mesh, cells);
    else if (binary)
      WriteXmlBinary(os, mesh, cells);
    else
      WriteXml(os, mesh, cells);
  });
}

void WritePvd(const std::vector<PvdEntry>& entries, const std::filesystem::path& path) {
  if (path.extension() != ".pvd") detail::Fail("path", path.string(), "the extension must be .pvd");
  std::set<double> seen;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const std::string field = std::string("entries[").append(std::to_string(i)).append("]");
    if (!std::isfinite(entries[i].timestep))
      detail::Fail(field + ".timestep", entries[i].timestep, "must be finite");
    if (!seen.insert(entries[i].timestep).second)
      detail::Fail(field + ".timestep", entries[i].timestep,
                   "is repeated: ParaView keeps one file per timestep");
  }
  WriteAtomically(path, [&](std::ostream& os) {
    os << "<?xml version=\"1.0\"?>\n"
          "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
          "  <Collection>\n";
    for (const PvdEntry& e : entries)
      os << "    <DataSet timestep=\"" << Shortest(e.timestep) << "\" group=\"\" part=\"0\" file=\""
         << XmlAttribute(e.file.generic_string()) << "\"/>\n";
    os << "  </Collection>\n</VTKFile>\n";
  });
}

}  // namespace aero
