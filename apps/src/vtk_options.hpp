#pragma once
// --vtk-encoding ascii|binary, shared by the commands that write surface files (run, inviscid,
// geometry), so that all three take the same values and say the same thing in --help.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "aero/error.hpp"
#include "aero/vtk.hpp"
#include "couple/case.hpp"

namespace aerocouple_cli {

inline void AddVtkEncodingOption(CLI::App& cmd, std::string& value) {
  cmd.add_option("--vtk-encoding", value,
                 "how the .vtu surface files store their arrays: ascii (numbers as text, "
                 "readable and diffable) or binary (raw little-endian bytes in an appended "
                 "block: about half the size and faster to load); ParaView reads both. "
                 "Default: the case's output.vtk_encoding, else ascii")
      ->check(CLI::IsMember({"ascii", "binary"}));
}

/// The encoding to write: the flag when given, else the case's. Binary exists for the XML files
/// only, so with the legacy .vtk format it is refused (aero::InvalidArgument: exit 2) rather than
/// quietly written as ASCII.
inline aero::VtkOptions VtkOptionsFor(const std::string& flag, const couple::Case& c,
                                      couple::VtkFormat format) {
  aero::VtkOptions o;
  o.encoding = c.output.vtk_encoding;
  if (flag == "ascii") o.encoding = aero::VtkEncoding::kAscii;
  if (flag == "binary") o.encoding = aero::VtkEncoding::kBinaryAppended;
  if (o.encoding == aero::VtkEncoding::kBinaryAppended && format == couple::VtkFormat::kVtk)
    throw aero::InvalidArgument(
        flag.empty() ? "output.vtk_encoding" : "--vtk-encoding", "binary",
        "needs the XML surface format (vtu); the legacy vtk format is written as ASCII only");
  return o;
}

/// Adds a written surface file to a .pvd series. Two points that map to one file name (a Mach
/// number repeated in the case, or two that round alike) leave the later one's data in the file,
/// so the file is listed once, at the later point.
inline void AddToSeries(std::vector<aero::PvdEntry>& series, double timestep,
                        const std::filesystem::path& file) {
  std::erase_if(series, [&](const aero::PvdEntry& e) { return e.file == file; });
  series.push_back({timestep, file});
}

}  // namespace aerocouple_cli
