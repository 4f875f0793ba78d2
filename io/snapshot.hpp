#pragma once
// Particle snapshots: extended XYZ (OVITO) and legacy VTK polydata with the
// wall rings as closed lines (ParaView). Both carry kind, cell, pressure,
// density and mass per particle.
#include <string>

#include "model/state.hpp"

namespace drycell {

std::string snapshot_extxyz(const State& s, const std::string& comment);
std::string snapshot_vtk(const State& s, const std::string& title);

}  // namespace drycell
