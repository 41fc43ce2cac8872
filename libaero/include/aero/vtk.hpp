#pragma once
// Surface output for ParaView: XML unstructured grid (.vtu) or legacy (.vtk), one cell per panel,
// with any per-panel scalar or vector fields, and .pvd collections that step through a series of
// them. Files are written to a temporary name and renamed, so a reader never sees a half-written
// file.
#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "aero/export.hpp"
#include "aero/mesh.hpp"

namespace aero {

struct PanelField {
  std::string name;
  int components = 1;          ///< 1 (scalar) or 3 (vector)
  std::vector<double> values;  ///< size = panels * components, panel-major
};

/// How the arrays of a .vtu file are stored. ParaView reads both.
enum class VtkEncoding {
  kAscii,           ///< numbers as text (17 significant digits): readable, diffable, large
  kBinaryAppended,  ///< raw little-endian bytes in <AppendedData encoding="raw">, UInt64 headers
};

struct VtkOptions {
  VtkEncoding encoding = VtkEncoding::kAscii;  ///< .vtu only: the legacy .vtk writer is ASCII
};

/// Writes `mesh` with `fields` (plus component id, ring, index, normal and area per cell, always,
/// and the component names: in .vtu a FieldData string array "component_names" indexed by the
/// component id, in .vtk the title line). The format is chosen by extension: ".vtu" XML, ".vtk"
/// legacy ASCII. Throws aero::InvalidArgument on a field of the wrong size or a binary encoding
/// asked of a .vtk file, std::runtime_error on an I/O failure.
AERO_EXPORT void WriteVtk(const Mesh& mesh, const std::vector<PanelField>& fields,
                          const std::filesystem::path& path, const VtkOptions& options = {});

/// One file of a .pvd collection.
struct PvdEntry {
  double timestep = 0.0;       ///< what ParaView's time slider shows (e.g. the Mach number)
  std::filesystem::path file;  ///< as written into the collection: relative to the .pvd's folder
};

/// Writes a ParaView collection (.pvd) listing `entries` in the given order. Throws
/// aero::InvalidArgument on a non-finite or repeated timestep (ParaView would merge or drop such
/// steps) or a path not ending in .pvd, std::runtime_error on an I/O failure.
AERO_EXPORT void WritePvd(const std::vector<PvdEntry>& entries, const std::filesystem::path& path);

}  // namespace aero
