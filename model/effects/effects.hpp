#pragma once
// Factories of the effects, one per file in this folder.
#include <memory>

#include "../effect.hpp"

namespace drycell::effects {
std::unique_ptr<Effect> make_continuity();
std::unique_ptr<Effect> make_density_diffusion();
std::unique_ptr<Effect> make_fluid_cohesion();
std::unique_ptr<Effect> make_equation_of_state();
std::unique_ptr<Effect> make_pressure_force();
std::unique_ptr<Effect> make_artificial_stress();
std::unique_ptr<Effect> make_viscous_force();
std::unique_ptr<Effect> make_osmotic_mass_transfer();
std::unique_ptr<Effect> make_moisture_removal();
std::unique_ptr<Effect> make_wall_stiffness();
std::unique_ptr<Effect> make_wall_damping();
std::unique_ptr<Effect> make_wall_bending();
std::unique_ptr<Effect> make_wall_contraction();
std::unique_ptr<Effect> make_wall_drying();
std::unique_ptr<Effect> make_wall_fluid_repulsion();
std::unique_ptr<Effect> make_wall_fluid_attraction();
std::unique_ptr<Effect> make_wall_wall_repulsion();
std::unique_ptr<Effect> make_cell_height();
std::unique_ptr<Effect> make_cell_height_reaction();
std::unique_ptr<Effect> make_smoothing_length();
std::unique_ptr<Effect> make_smoothing_length_fluid_spacing();
std::unique_ptr<Effect> make_pectin();
std::unique_ptr<Effect> make_cell_cell_repulsion();
std::unique_ptr<Effect> make_cell_cell_repulsion_segment();
std::unique_ptr<Effect> make_relaxation_damping();

// fluid_cohesion's pair shape cos(3 pi r / (2H)) for r < H, 0 beyond (D30),
// as the effect evaluates it (a table, fluid_cohesion.cpp).
double cohesion_shape(double r, double H);
}  // namespace drycell::effects
