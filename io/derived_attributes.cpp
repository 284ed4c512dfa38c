// DerivedParameters <-> HDF5 attributes through one field table.
#include "io/derived_attributes.hpp"

#include <array>
#include <cstdint>
#include <utility>

#include "io/hdf5_file.hpp"

namespace crater {

namespace {

using RealField = std::pair<const char*, double DerivedParameters::*>;
constexpr std::array<RealField, 32> kRealFields{{
    {"d_p", &DerivedParameters::d_p},
    {"d_max", &DerivedParameters::d_max},
    {"density", &DerivedParameters::density},
    {"m_smallest", &DerivedParameters::m_smallest},
    {"m_g", &DerivedParameters::m_g},
    {"m_eff", &DerivedParameters::m_eff},
    {"r_eff", &DerivedParameters::r_eff},
    {"inertia_factor", &DerivedParameters::inertia_factor},
    {"k_n", &DerivedParameters::k_n},
    {"k_t", &DerivedParameters::k_t},
    {"gamma_n", &DerivedParameters::gamma_n},
    {"gamma_t", &DerivedParameters::gamma_t},
    {"mu", &DerivedParameters::mu},
    {"restitution", &DerivedParameters::restitution},
    {"reference_speed", &DerivedParameters::reference_speed},
    {"t_col", &DerivedParameters::t_col},
    {"dt", &DerivedParameters::dt},
    {"dt_stable", &DerivedParameters::dt_stable},
    {"stiffness_scale", &DerivedParameters::stiffness_scale},
    {"v_a", &DerivedParameters::v_a},
    {"grain_speed", &DerivedParameters::grain_speed},
    {"v0", &DerivedParameters::v0},
    {"v0_over_va", &DerivedParameters::v0_over_va},
    {"v0_over_grain_speed", &DerivedParameters::v0_over_grain_speed},
    {"intruder_diameter", &DerivedParameters::intruder_diameter},
    {"intruder_mass", &DerivedParameters::intruder_mass},
    {"beta", &DerivedParameters::beta},
    {"p_beta", &DerivedParameters::p_beta},
    {"b_study", &DerivedParameters::b_study},
    {"b_measured", &DerivedParameters::b_measured},
    {"t_col_at_v0", &DerivedParameters::t_col_at_v0},
    {"duration", &DerivedParameters::duration},
}};

}  // namespace

void write_derived_attributes(hid_t loc, const DerivedParameters& p) {
  for (const auto& [name, member] : kRealFields)
    hdf5::write_attribute(loc, name, p.*member);
  hdf5::write_attribute(loc, "grain_mass", p.grain_mass);
  hdf5::write_attribute(loc, "gamma_n_derived", static_cast<std::int64_t>(p.gamma_n_derived));
  hdf5::write_attribute(loc, "has_intruder", static_cast<std::int64_t>(p.has_intruder));
  hdf5::write_attribute(loc, "grain_count", p.grain_count);
  hdf5::write_attribute(loc, "steps", p.steps);
  hdf5::write_attribute(loc, "memory_bytes", static_cast<std::int64_t>(p.memory_bytes));
}

DerivedParameters read_derived_attributes(hid_t loc, const std::string& where) {
  DerivedParameters p;
  for (const auto& [name, member] : kRealFields)
    p.*member = hdf5::read_double_attribute(loc, name, where);
  p.grain_mass = hdf5::read_double_array_attribute(loc, "grain_mass", where);
  p.gamma_n_derived = hdf5::read_int_attribute(loc, "gamma_n_derived", where) != 0;
  p.has_intruder = hdf5::read_int_attribute(loc, "has_intruder", where) != 0;
  p.grain_count = hdf5::read_int_attribute(loc, "grain_count", where);
  p.steps = hdf5::read_int_attribute(loc, "steps", where);
  p.memory_bytes = static_cast<std::size_t>(hdf5::read_int_attribute(loc, "memory_bytes", where));
  return p;
}

}  // namespace crater
