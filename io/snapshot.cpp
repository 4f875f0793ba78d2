#include "snapshot.hpp"

#include <iomanip>
#include <sstream>

namespace drycell {

std::string snapshot_extxyz(const State& s, const std::string& comment) {
  std::ostringstream o;
  o << std::setprecision(9);
  o << s.p.size() << "\n";
  o << "Properties=species:S:1:pos:R:3:cell:I:1:velo:R:2:pressure:R:1:density:R:1:mass:R:1"
    << " Time=" << s.time << " Comment=\"" << comment << "\"\n";
  for (int i = 0; i < s.p.size(); ++i) {
    o << (s.p.is_fluid(i) ? "F" : "W") << " " << s.p.x(0, i) << " " << s.p.x(1, i) << " 0 " << s.p.cell[i]
      << " " << s.p.v(0, i) << " " << s.p.v(1, i) << " " << s.p.pressure[i] << " " << s.p.rho[i] << " "
      << s.p.mass[i] << "\n";
  }
  return o.str();
}

std::string snapshot_vtk(const State& s, const std::string& title) {
  std::ostringstream o;
  o << std::setprecision(9);
  const int n = s.p.size();
  o << "# vtk DataFile Version 3.0\n" << title << "\nASCII\nDATASET POLYDATA\n";
  o << "POINTS " << n << " double\n";
  for (int i = 0; i < n; ++i) o << s.p.x(0, i) << " " << s.p.x(1, i) << " 0\n";
  int nwall = 0;
  for (const auto& c : s.cells) nwall += c.wall_count;
  o << "VERTICES " << n << " " << 2 * n << "\n";
  for (int i = 0; i < n; ++i) o << "1 " << i << "\n";
  o << "LINES " << s.cells.size() << " " << nwall + 2 * static_cast<int>(s.cells.size()) << "\n";
  for (const auto& c : s.cells) {
    o << c.wall_count + 1;
    for (int e = 0; e <= c.wall_count; ++e) o << " " << c.wall(e);
    o << "\n";
  }
  o << "POINT_DATA " << n << "\nSCALARS kind int 1\nLOOKUP_TABLE default\n";
  for (int i = 0; i < n; ++i) o << (s.p.is_fluid(i) ? 0 : 1) << "\n";
  o << "SCALARS cell int 1\nLOOKUP_TABLE default\n";
  for (int i = 0; i < n; ++i) o << s.p.cell[i] << "\n";
  o << "SCALARS pressure double 1\nLOOKUP_TABLE default\n";
  for (int i = 0; i < n; ++i) o << s.p.pressure[i] << "\n";
  o << "SCALARS density double 1\nLOOKUP_TABLE default\n";
  for (int i = 0; i < n; ++i) o << s.p.rho[i] << "\n";
  o << "VECTORS velocity double\n";
  for (int i = 0; i < n; ++i) o << s.p.v(0, i) << " " << s.p.v(1, i) << " 0\n";
  return o.str();
}

}  // namespace drycell
